// A dependency-free MAVLink v2 encoder for the detector's telemetry, and a v2 packet reader.
// Message layouts and CRC_EXTRA from the MAVLink common/minimal dialects (docs/mavlink.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "lgmd/core/record.hpp"

namespace lgmd::link::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;  ///< first byte of a v2 packet
inline constexpr std::size_t kHeaderSize = 10;  ///< magic .. 24-bit msgid
inline constexpr std::size_t kChecksumSize = 2;
inline constexpr std::size_t kSignatureSize = 13;  ///< present when incompat_flags bit 0 is set
inline constexpr std::size_t kMaxPacket = kHeaderSize + 255 + kChecksumSize + kSignatureSize;
/// Big enough for every packet this encoder writes (DISTANCE_SENSOR, 39-byte payload).
inline constexpr std::size_t kMaxOwnPacket = kHeaderSize + 39 + kChecksumSize;

/// A message this encoder writes: id, CRC_EXTRA (the dialect's seed for the checksum) and full length.
struct MessageInfo {
  std::uint32_t id;
  std::uint8_t crc_extra;
  std::uint8_t length;
};
inline constexpr MessageInfo kHeartbeat{0, 50, 9};
inline constexpr MessageInfo kDistanceSensor{132, 85, 39};
inline constexpr MessageInfo kDebugVect{250, 49, 30};
inline constexpr MessageInfo kNamedValueFloat{251, 170, 18};

inline constexpr std::uint8_t kTypeOnboardController = 18;      ///< MAV_TYPE_ONBOARD_CONTROLLER
inline constexpr std::uint8_t kAutopilotInvalid = 8;            ///< MAV_AUTOPILOT_INVALID: not a flight controller
inline constexpr std::uint8_t kStateActive = 4;                 ///< MAV_STATE_ACTIVE
inline constexpr std::uint8_t kComponentOnboardComputer = 191;  ///< MAV_COMP_ID_ONBOARD_COMPUTER
inline constexpr std::uint8_t kSensorRotationNone = 0;          ///< MAV_SENSOR_ROTATION_NONE: facing forward
inline constexpr std::uint8_t kDistanceSensorUnknown = 4;       ///< MAV_DISTANCE_SENSOR_UNKNOWN

/// CRC_EXTRA of the four messages above, or -1 for any other id.
int own_crc_extra(std::uint32_t msgid);

/// DISTANCE_SENSOR fields (cm, as the message has them).
struct DistanceSensor {
  std::uint32_t time_boot_ms = 0;
  std::uint16_t min_distance = 0;
  std::uint16_t max_distance = 0;
  std::uint16_t current_distance = 0;
  std::uint8_t type = kDistanceSensorUnknown;
  std::uint8_t id = 0;
  std::uint8_t orientation = kSensorRotationNone;
  std::uint8_t covariance = 255;  ///< UINT8_MAX: unknown
};

/// Packs MAVLink v2 packets: sequence numbers 0..255 wrapping, trailing zero payload bytes
/// truncated (keeping at least one byte), no signing. Every method returns the packet size,
/// or 0 if `out` is shorter than kMaxOwnPacket.
class Encoder {
 public:
  Encoder(std::uint8_t system_id, std::uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}

  /// HEARTBEAT of an onboard companion: MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID, active.
  std::size_t heartbeat(std::span<std::uint8_t> out);
  /// NAMED_VALUE_FLOAT; `name` is cut to 10 characters.
  std::size_t named_value_float(std::uint32_t time_boot_ms, const char* name, float value, std::span<std::uint8_t> out);
  /// DEBUG_VECT; `name` is cut to 10 characters.
  std::size_t debug_vect(std::uint64_t time_usec, const char* name, float x, float y, float z,
                         std::span<std::uint8_t> out);
  std::size_t distance_sensor(const DistanceSensor& message, std::span<std::uint8_t> out);
  /// Any message: `payload` is the full, untruncated payload in wire order.
  std::size_t pack(const MessageInfo& message, std::span<const std::uint8_t> payload, std::span<std::uint8_t> out);

  [[nodiscard]] std::uint8_t next_seq() const { return seq_; }

 private:
  std::uint8_t system_id_;
  std::uint8_t component_id_;
  std::uint8_t seq_ = 0;
};

/// How the detector's records become telemetry (docs/mavlink.md).
struct TelemetryOptions {
  std::uint8_t system_id = 1;
  std::uint8_t component_id = kComponentOnboardComputer;
  std::uint16_t collision_distance_cm = 100;  ///< reported on a collision
  std::uint16_t min_distance_cm = 10;
  std::uint16_t max_distance_cm = 400;
};

/// The packets for one record, each to be sent as its own datagram.
struct PacketBatch {
  static constexpr std::size_t kMaxPackets = 5;
  std::uint8_t data[kMaxPackets][kMaxOwnPacket] = {};
  std::size_t size[kMaxPackets] = {};
  std::size_t count = 0;
  [[nodiscard]] std::span<const std::uint8_t> packet(std::size_t i) const { return {data[i], size[i]}; }
};

/// Turns records into MAVLink: a HEARTBEAT first and then whenever 1000 ms have passed since
/// the last one; NAMED_VALUE_FLOAT "LGMD" (100 * kappa) and "FFI"; DEBUG_VECT "LGMD"
/// (x = K, y = kappa, z = FFI); and on a collision a forward DISTANCE_SENSOR.
class Telemetry {
 public:
  explicit Telemetry(const TelemetryOptions& options)
      : options_(options), encoder_(options.system_id, options.component_id) {}
  /// Encodes the packets for `record` at `time_boot_ms` (ms since the sender started) into `out`.
  void encode(const Record& record, std::uint32_t time_boot_ms, PacketBatch& out);

 private:
  TelemetryOptions options_;
  Encoder encoder_;
  bool sent_heartbeat_ = false;
  std::uint32_t last_heartbeat_ms_ = 0;
};

/// One MAVLink packet found by Reader. The pointers are valid only during the handler call.
struct Packet {
  std::uint32_t msgid = 0;
  std::uint8_t seq = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  bool checked = false;                   ///< the CRC was verified (the id's CRC_EXTRA is known)
  std::span<const std::uint8_t> payload;  ///< as sent, possibly truncated
};

/// What Reader saw.
struct ReaderStats {
  std::uint32_t packets = 0;    ///< packets delivered (checked or not)
  std::uint32_t unchecked = 0;  ///< of those, with an id whose CRC_EXTRA the lookup did not know
  std::uint32_t bad_crc = 0;    ///< candidates rejected for their checksum
  std::uint32_t garbage_bytes = 0;
};

/// Splits a byte stream into MAVLink v2 packets and checks each CRC whose CRC_EXTRA `crc_extra`
/// knows (returns -1 otherwise); packets of unknown ids are delivered unchecked. v1 bytes are garbage.
class Reader {
 public:
  using CrcExtraLookup = int (*)(std::uint32_t msgid);
  using PacketHandler = void (*)(const Packet& packet, void* context);

  explicit Reader(CrcExtraLookup crc_extra = own_crc_extra) : crc_extra_(crc_extra) {}
  void feed(std::span<const std::uint8_t> bytes, PacketHandler handler, void* context);
  [[nodiscard]] const ReaderStats& stats() const { return stats_; }

 private:
  void scan(PacketHandler handler, void* context);
  void drop(std::size_t count);

  CrcExtraLookup crc_extra_;
  std::uint8_t buffer_[kMaxPacket] = {};
  std::size_t size_ = 0;
  ReaderStats stats_{};
};

}  // namespace lgmd::link::mavlink
