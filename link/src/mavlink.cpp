#include "lgmd/link/mavlink.hpp"

#include <cstring>

#include "bytes.hpp"
#include "lgmd/link/crc.hpp"

namespace lgmd::link::mavlink {

namespace {

void put_name(detail::Writer& w, const char* name) {
  char field[10] = {};
  for (std::size_t i = 0; i < sizeof field && name[i] != '\0'; ++i) {
    field[i] = name[i];
  }
  w.bytes(field, sizeof field);
}

}  // namespace

int own_crc_extra(std::uint32_t msgid) {
  for (const MessageInfo& m : {kHeartbeat, kDistanceSensor, kDebugVect, kNamedValueFloat}) {
    if (m.id == msgid) {
      return m.crc_extra;
    }
  }
  return -1;
}

std::size_t Encoder::pack(const MessageInfo& message, std::span<const std::uint8_t> payload,
                          std::span<std::uint8_t> out) {
  // MAVLink 2 drops trailing zero bytes of the payload; the receiver zero-fills them back.
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0) {
    --length;
  }
  const std::size_t size = kHeaderSize + length + kChecksumSize;
  if (out.size() < size || payload.size() > 255) {
    return 0;
  }
  detail::Writer w(out.data());
  w.u8(kMagicV2);
  w.u8(static_cast<std::uint8_t>(length));
  w.u8(0);  // incompat_flags: not signed
  w.u8(0);  // compat_flags
  w.u8(seq_);
  w.u8(system_id_);
  w.u8(component_id_);
  w.u8(static_cast<std::uint8_t>(message.id));
  w.u8(static_cast<std::uint8_t>(message.id >> 8));
  w.u8(static_cast<std::uint8_t>(message.id >> 16));
  w.bytes(payload.data(), length);
  std::uint16_t crc = crc16_mcrf4xx(out.data() + 1, kHeaderSize - 1 + length);
  crc = crc16_mcrf4xx(&message.crc_extra, 1, crc);
  w.u16(crc);
  seq_ = static_cast<std::uint8_t>(seq_ + 1);
  return size;
}

std::size_t Encoder::heartbeat(std::span<std::uint8_t> out) {
  std::uint8_t payload[kHeartbeat.length];
  detail::Writer w(payload);
  w.u32(0);  // custom_mode
  w.u8(kTypeOnboardController);
  w.u8(kAutopilotInvalid);
  w.u8(0);  // base_mode: no flags
  w.u8(kStateActive);
  w.u8(3);  // mavlink_version: always 3
  return pack(kHeartbeat, payload, out);
}

std::size_t Encoder::named_value_float(std::uint32_t time_boot_ms, const char* name, float value,
                                       std::span<std::uint8_t> out) {
  std::uint8_t payload[kNamedValueFloat.length];
  detail::Writer w(payload);
  w.u32(time_boot_ms);
  w.f32(value);
  put_name(w, name);
  return pack(kNamedValueFloat, payload, out);
}

std::size_t Encoder::debug_vect(std::uint64_t time_usec, const char* name, float x, float y, float z,
                                std::span<std::uint8_t> out) {
  std::uint8_t payload[kDebugVect.length];
  detail::Writer w(payload);
  w.u64(time_usec);
  w.f32(x);
  w.f32(y);
  w.f32(z);
  put_name(w, name);
  return pack(kDebugVect, payload, out);
}

std::size_t Encoder::distance_sensor(const DistanceSensor& m, std::span<std::uint8_t> out) {
  std::uint8_t payload[kDistanceSensor.length] = {};  // extensions (fov, quaternion, quality) stay 0: unknown
  detail::Writer w(payload);
  w.u32(m.time_boot_ms);
  w.u16(m.min_distance);
  w.u16(m.max_distance);
  w.u16(m.current_distance);
  w.u8(m.type);
  w.u8(m.id);
  w.u8(m.orientation);
  w.u8(m.covariance);
  return pack(kDistanceSensor, payload, out);
}

void Telemetry::encode(const Record& record, std::uint32_t time_boot_ms, PacketBatch& out) {
  out.count = 0;
  auto add = [&out](std::size_t size) {
    if (size != 0) {
      out.size[out.count++] = size;
    }
  };
  if (!sent_heartbeat_ || time_boot_ms - last_heartbeat_ms_ >= 1000) {
    add(encoder_.heartbeat(out.data[out.count]));
    sent_heartbeat_ = true;
    last_heartbeat_ms_ = time_boot_ms;
  }
  const auto kappa = static_cast<float>(record.kappa);
  const auto ffi = static_cast<float>(record.ffi);
  add(encoder_.named_value_float(time_boot_ms, "LGMD", 100.0F * kappa, out.data[out.count]));
  add(encoder_.named_value_float(time_boot_ms, "FFI", ffi, out.data[out.count]));
  add(encoder_.debug_vect(static_cast<std::uint64_t>(time_boot_ms) * 1000U, "LGMD", static_cast<float>(record.K), kappa,
                          ffi, out.data[out.count]));
  if (record.collision) {
    DistanceSensor d;
    d.time_boot_ms = time_boot_ms;
    d.min_distance = options_.min_distance_cm;
    d.max_distance = options_.max_distance_cm;
    d.current_distance = options_.collision_distance_cm;
    add(encoder_.distance_sensor(d, out.data[out.count]));
  }
}

void Reader::feed(std::span<const std::uint8_t> bytes, PacketHandler handler, void* context) {
  for (const std::uint8_t byte : bytes) {
    if (size_ == 0 && byte != kMagicV2) {
      ++stats_.garbage_bytes;
      continue;
    }
    buffer_[size_++] = byte;
    scan(handler, context);
  }
}

void Reader::drop(std::size_t count) {
  std::memmove(buffer_, buffer_ + count, size_ - count);
  size_ -= count;
}

void Reader::scan(PacketHandler handler, void* context) {
  while (size_ > 0) {
    if (buffer_[0] != kMagicV2) {
      drop(1);
      ++stats_.garbage_bytes;
      continue;
    }
    if (size_ < 3) {
      return;
    }
    const std::uint8_t incompat = buffer_[2];
    if ((incompat & ~1U) != 0) {  // a flag we do not understand: the spec says drop the packet
      drop(1);
      ++stats_.garbage_bytes;
      continue;
    }
    const std::size_t length = buffer_[1];
    const std::size_t total = kHeaderSize + length + kChecksumSize + ((incompat & 1U) != 0 ? kSignatureSize : 0);
    if (size_ < total) {
      return;
    }
    Packet packet;
    packet.seq = buffer_[4];
    packet.system_id = buffer_[5];
    packet.component_id = buffer_[6];
    packet.msgid =
        buffer_[7] | (static_cast<std::uint32_t>(buffer_[8]) << 8U) | (static_cast<std::uint32_t>(buffer_[9]) << 16U);
    packet.payload = {buffer_ + kHeaderSize, length};
    const int extra = crc_extra_(packet.msgid);
    if (extra >= 0) {
      std::uint16_t crc = crc16_mcrf4xx(buffer_ + 1, kHeaderSize - 1 + length);
      const auto seed = static_cast<std::uint8_t>(extra);
      crc = crc16_mcrf4xx(&seed, 1, crc);
      const std::size_t at = kHeaderSize + length;
      if (crc != (buffer_[at] | (buffer_[at + 1] << 8))) {
        ++stats_.bad_crc;
        drop(1);
        ++stats_.garbage_bytes;
        continue;
      }
      packet.checked = true;
    } else {
      ++stats_.unchecked;
    }
    ++stats_.packets;
    handler(packet, context);
    drop(total);
  }
}

}  // namespace lgmd::link::mavlink
