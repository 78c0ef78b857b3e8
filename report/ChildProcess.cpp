// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/ChildProcess.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace hydrosim {

int runProgram(const std::vector<std::string>& args, const std::filesystem::path& dir, std::string& output) {
    // Everything the child needs is built before fork: after it only async-signal-safe calls.
    const std::string dirText = dir.string();
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    int pipeFd[2];
    if (::pipe(pipeFd) != 0)
        throw std::runtime_error("cannot create a pipe for " + args.front() + ": " + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(pipeFd[0]);
        ::close(pipeFd[1]);
        throw std::runtime_error("cannot start " + args.front() + ": " + std::strerror(errno));
    }
    if (pid == 0) {
        ::dup2(pipeFd[1], STDOUT_FILENO);
        ::dup2(pipeFd[1], STDERR_FILENO);
        ::close(pipeFd[0]);
        ::close(pipeFd[1]);
        const int devNull = ::open("/dev/null", O_RDONLY);
        if (devNull >= 0) ::dup2(devNull, STDIN_FILENO);
        if (::chdir(dirText.c_str()) != 0) ::_exit(126);
        ::execvp(argv[0], const_cast<char* const*>(argv.data()));
        ::_exit(127); // the shell's "command not found"
    }
    ::close(pipeFd[1]);
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(pipeFd[0], buf, sizeof buf);
        if (n > 0) output.append(buf, std::size_t(n));
        else if (n == 0 || errno != EINTR) break;
    }
    ::close(pipeFd[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

} // namespace hydrosim
