// The detector's side of live parameter tuning: answers ParamSet/ParamGet with a ParamAck.
#pragma once

#include "lgmd/core/params.hpp"
#include "lgmd/link/protocol.hpp"

namespace lgmd::link {

/// Applies `request` through lgmd::set_param (so the link accepts exactly what files and --set
/// accept). On refusal `params` is unchanged and the ack carries the value still in use.
ParamAck handle(Params& params, const ParamSet& request);

/// Reads the parameter `request.id`.
ParamAck handle(const Params& params, const ParamGet& request);

}  // namespace lgmd::link
