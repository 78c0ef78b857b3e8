// SPDX-License-Identifier: Apache-2.0
#include "OutOfMemoryHandler.h"

#include <hydrosim/report/OutputSet.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <new>
#include <sys/mman.h>
#include <unistd.h>

#ifdef HYDROSIM_WITH_MIMALLOC
#include <mimalloc.h>
#endif

namespace hydrosim {

namespace {

// Enough for mimalloc to map a segment (32 MB) again, and what removing a folder allocates.
constexpr std::size_t kReserve_bytes = 64u << 20;
void* gReserve = MAP_FAILED;

// The process's address-space size [bytes] from /proc/self/statm, without allocating; 0 if unknown.
double addressSpace_bytes() {
    const int fd = ::open("/proc/self/statm", O_RDONLY);
    if (fd < 0) return 0;
    char text[64] = {};
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0) return 0;
    return std::strtod(text, nullptr) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

void outOfMemory() {
    // Once: an allocation that fails in here (removing the folders) ends the process at once,
    // rather than locking abandonOutputSets' mutex a second time on this thread.
    static std::atomic<bool> entered{false};
    if (entered.exchange(true)) std::_Exit(3);
    std::set_new_handler(nullptr);
    const double size = addressSpace_bytes();
    if (gReserve != MAP_FAILED) ::munmap(gReserve, kReserve_bytes);
    gReserve = MAP_FAILED;
    // The folders first (the reserve gave them the memory), so that the line can say what is left.
    const AbandonedOutputs left = abandonOutputSets();
    char line[320];
    const int n =
        std::snprintf(line, sizeof line,
                      "hydrosim: out of memory: an allocation failed at %.3g GB of address space (the "
                      "limit of ulimit -v or -d, or the machine's memory); %s\n",
                      size / 1e9, left.committed ? abandonedOutputsInWords(left).c_str() : "no outputs written");
    if (n > 0) (void)!::write(STDERR_FILENO, line, static_cast<std::size_t>(n));
    std::_Exit(3);
}

#ifdef HYDROSIM_WITH_MIMALLOC
// mimalloc's C core finds no new handler (Debian's build binds std::get_new_handler to its own
// weak stand-in) and aborts; its error callback comes first, ENOMEM for memory run out.
void mimallocError(int err, void*) {
    if (err == ENOMEM) outOfMemory();
}
#endif

} // namespace

void installOutOfMemoryHandler() {
#ifdef HYDROSIM_WITH_MIMALLOC
    mi_register_error(mimallocError, nullptr);
#endif
    gReserve =
        ::mmap(nullptr, kReserve_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    std::set_new_handler(outOfMemory);
}

} // namespace hydrosim
