// SPDX-License-Identifier: Apache-2.0
#pragma once
// An allocation that fails anywhere in the executables ends the process with exit 3, one line on
// stderr that says memory ran out and at what address-space size, and the staging folders
// removed (report/OutputSet.h). Without it the allocator (mimalloc, which has no exception to
// throw from its C core) calls abort(): exit 134, nothing said, the staging folder left.
//
// The handler needs memory of its own to remove the folders, when none is left: a reserve of
// address space mapped at installation (untouched, so it costs no resident memory, but it counts
// against ulimit -v and -d) is unmapped first.

namespace hydrosim {

// As std::set_new_handler, once, at the start of main.
void installOutOfMemoryHandler();

} // namespace hydrosim
