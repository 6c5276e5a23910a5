// The link outputs of `lgmd detect` (and later `lgmd fly`): --serial, --baud, --mavlink.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "lgmd/core/params.hpp"
#include "lgmd/core/record.hpp"
#include "lgmd/link/sinks.hpp"

namespace lgmd::cli {

struct LinkOptions {
  std::string serial;      ///< --serial DEVICE|FILE: detector link frames
  int baud = 115200;       ///< --baud
  std::string mavlink;     ///< --mavlink udp:HOST:PORT
  int system_id = 1;       ///< --mavlink-sysid
  int component_id = 191;  ///< --mavlink-compid (MAV_COMP_ID_ONBOARD_COMPUTER)
};

/// Adds the link options to `command`.
void add_link_options(CLI::App& command, LinkOptions& options);

/// The sinks the options ask for; opening them throws link::LinkError with a one-line message.
class LinkOutputs {
 public:
  LinkOutputs(const LinkOptions& options, const Params& params);
  void write(const Record& record);
  /// Sends the serial link's final status and waits until it has left the port.
  void finish();

 private:
  std::optional<link::SerialSink> serial_;
  std::optional<link::MavlinkUdpSink> mavlink_;
};

}  // namespace lgmd::cli
