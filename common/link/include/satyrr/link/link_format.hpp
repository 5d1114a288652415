#pragma once
// Human-readable link figures for the status thread and the exit summary (allocates; never
// call from the arrival path or the loop).
#include <string>

#include "satyrr/link/link_snapshot.hpp"

namespace satyrr::link {

const char* to_string(LinkSide side);
const char* to_string(OneWayMethod method);

// One line, e.g.
// link[hmi] rx 12345 lost 3 (w 0.02% t 0.02%) run 2 reord 1 dup 0 sup 2034 foreign 0 replay 0
//   | 1way(sync) p50 0.210 p99 0.450 max 1.200 ms | age p50 .. | rtt p50 .. | off +0.012 ms | dl 0
//   ll 0
std::string format_status(const LinkSnapshot& s);

// Several lines: counts, window and lifetime histograms, method and offset, DDS signals.
std::string format_summary(const LinkReport& r);

}  // namespace satyrr::link
