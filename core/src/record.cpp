#include "lgmd/core/record.hpp"

namespace lgmd {

std::string_view command_name(Command command) {
  switch (command) {
    case Command::avoid: return "avoid";
    case Command::slowdown: return "slowdown";
    case Command::cruise: break;
  }
  return "cruise";
}

}  // namespace lgmd
