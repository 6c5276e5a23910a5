#include "lgmd/link/param_service.hpp"

namespace lgmd::link {

ParamAck handle(Params& params, const ParamSet& request) {
  if (request.id >= param_table().size()) {
    return {request.id, ParamResult::unknown_id, 0.0};
  }
  const bool ok = set_param(params, request.id, request.value).ok();
  return {request.id, ok ? ParamResult::ok : ParamResult::rejected, get_param(params, request.id)};
}

ParamAck handle(const Params& params, const ParamGet& request) {
  if (request.id >= param_table().size()) {
    return {request.id, ParamResult::unknown_id, 0.0};
  }
  return {request.id, ParamResult::ok, get_param(params, request.id)};
}

bool handle(Params& params, const Frame& frame, ParamAck& ack) {
  if (ParamSet set; parse(frame, set)) {
    ack = handle(params, set);
    return true;
  }
  if (ParamGet get; parse(frame, get)) {
    ack = handle(params, get);
    return true;
  }
  return false;
}

}  // namespace lgmd::link
