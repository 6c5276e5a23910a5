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

/// Answers the request in `frame` if it is a well-formed ParamSet or ParamGet: sets `ack` (and,
/// for a set, `params`) as the handlers above do and returns true. For any other frame (a result,
/// a status, an ack, a malformed payload) returns false and changes nothing.
bool handle(Params& params, const Frame& frame, ParamAck& ack);

}  // namespace lgmd::link
