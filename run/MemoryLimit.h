// SPDX-License-Identifier: Apache-2.0
#pragma once
// How much memory this process may take [bytes]: the smallest of its address-space and data
// limits (ulimit -v, ulimit -d) and the memory the machine has available (MemAvailable), so that
// a run whose recorders alone would not fit is refused before it starts rather than dying in the
// allocator (mimalloc aborts on a failed operator new).
#include <cstddef>
#include <string>

namespace hydrosim {

double processMemoryLimit_bytes();

// InputError (naming what, with count items of bytesEach) when count * bytesEach exceeds half
// of processMemoryLimit_bytes(): the rest of a run (Simbody's system, the allocator's own
// reservations) needs room too.
void checkMemoryFits(const char* what, std::size_t count, double bytesEach, const std::string& where);

} // namespace hydrosim
