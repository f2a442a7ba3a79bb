#include "hexswarm/app/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>

#include "hexswarm/core/errors.h"

namespace hexswarm::process {
namespace {

using Clock = std::chrono::steady_clock;

// What the child does between fork and exec, prepared before the fork so
// that the child only makes async-signal-safe calls.
struct Plan {
  std::vector<char*> argv;
  int in[2] = {-1, -1};
  int out[2] = {-1, -1};
  int err[2] = {-1, -1};
};

[[noreturn]] void Fail(const std::string& what) {
  throw Error("cannot start a process: " + what + ": " + std::strerror(errno));
}

void MakePipe(int fds[2]) {
  if (pipe2(fds, O_CLOEXEC) != 0) Fail("pipe");
}

int OpenFlags(const Sink& sink) {
  return O_WRONLY | O_CREAT | O_CLOEXEC | (sink.kind == Sink::Kind::kAppend ? O_APPEND : O_TRUNC);
}

// In the child: point `target` (1 or 2) where the sink says.
void Redirect(const Sink& sink, int target, const int pipe_fds[2]) {
  int fd = -1;
  switch (sink.kind) {
    case Sink::Kind::kInherit: return;
    case Sink::Kind::kNull: fd = open("/dev/null", O_WRONLY | O_CLOEXEC); break;
    case Sink::Kind::kPipe: fd = pipe_fds[1]; break;
    case Sink::Kind::kTruncate:
    case Sink::Kind::kAppend: fd = open(sink.path.c_str(), OpenFlags(sink), 0644); break;
    case Sink::Kind::kStderr: fd = STDERR_FILENO; break;
  }
  if (fd >= 0) dup2(fd, target);
}

[[noreturn]] void BecomeChild(const Spec& spec, const Plan& plan, pid_t parent) {
  if (spec.process_group >= 0) setpgid(0, spec.process_group);
  if (spec.die_with_parent) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);  // the parent died before prctl
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (spec.input) dup2(plan.in[0], STDIN_FILENO);
  if (spec.err_to_out) {
    Redirect(spec.out, STDOUT_FILENO, plan.out);
    dup2(STDOUT_FILENO, STDERR_FILENO);
  } else {  // stderr first: Sink::ToStderr means where stderr ends up
    Redirect(spec.err, STDERR_FILENO, plan.err);
    Redirect(spec.out, STDOUT_FILENO, plan.out);
  }
  execvp(plan.argv[0], plan.argv.data());
  _exit(127);
}

void Feed(int fd, const std::string& input) {
  std::size_t written = 0;
  while (written < input.size()) {
    const ssize_t n = write(fd, input.data() + written, input.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  close(fd);
}

void CloseIfOpen(int fd) {
  if (fd >= 0) close(fd);
}

Status FromWait(int raw) {
  Status s;
  if (WIFEXITED(raw)) {
    s.exited = true;
    s.code = WEXITSTATUS(raw);
  } else if (WIFSIGNALED(raw)) {
    s.signal = WTERMSIG(raw);
  } else {
    s.exited = true;
    s.code = 255;
  }
  return s;
}

}  // namespace

std::string Status::Describe() const {
  return exited ? "exited with code " + std::to_string(code)
                : "killed by signal " + std::to_string(signal);
}

Started Start(const Spec& spec) {
  if (spec.argv.empty()) throw Error("cannot start a process: empty command");
  Plan plan;
  for (const std::string& a : spec.argv) plan.argv.push_back(const_cast<char*>(a.c_str()));
  plan.argv.push_back(nullptr);
  if (spec.input) MakePipe(plan.in);
  if (spec.out.kind == Sink::Kind::kPipe) MakePipe(plan.out);
  if (!spec.err_to_out && spec.err.kind == Sink::Kind::kPipe) MakePipe(plan.err);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) Fail("fork");
  if (pid == 0) BecomeChild(spec, plan, parent);
  if (spec.process_group >= 0) setpgid(pid, spec.process_group == 0 ? pid : spec.process_group);
  CloseIfOpen(plan.in[0]);
  CloseIfOpen(plan.out[1]);
  CloseIfOpen(plan.err[1]);
  if (spec.input) Feed(plan.in[1], *spec.input);
  return Started{pid, plan.out[0], plan.err[0]};
}

std::optional<Status> Poll(pid_t pid) {
  int raw = 0;
  const pid_t r = waitpid(pid, &raw, WNOHANG);
  if (r == pid) return FromWait(raw);
  if (r < 0 && errno != EINTR) return Status{true, 255, 0};  // not ours, or gone
  return std::nullopt;
}

std::optional<Status> WaitFor(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (auto status = Poll(pid)) return status;
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

Status Wait(pid_t pid) {
  int raw = 0;
  while (waitpid(pid, &raw, 0) < 0) {
    if (errno != EINTR) return Status{true, 255, 0};
  }
  return FromWait(raw);
}

void Kill(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGKILL);
  Wait(pid);
}

int Run(const Spec& spec) { return Wait(Start(spec).pid).ExitCode(); }

Captured Collect(const Started& child, std::chrono::milliseconds timeout) {
  Captured c;
  const auto deadline = Clock::now() + timeout;
  pollfd fds[2] = {{child.out_fd, POLLIN, 0}, {child.err_fd, POLLIN, 0}};
  std::string* sinks[2] = {&c.out, &c.err};
  int open_fds = (child.out_fd >= 0 ? 1 : 0) + (child.err_fd >= 0 ? 1 : 0);
  bool killed = false;
  while (open_fds > 0) {
    if (!killed && Clock::now() > deadline) {
      // Killed and reaped; what its own children still hold open is not
      // waited for: one last read of what is there.
      Kill(child.pid);
      killed = true;
    }
    if (poll(fds, 2, killed ? 0 : 100) <= 0) {
      if (killed) break;
      continue;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      char buf[4096];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& p : fds) CloseIfOpen(p.fd);
  if (killed) return c;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  c.status = WaitFor(child.pid, std::max(left, std::chrono::milliseconds(0)));
  if (!c.status) Kill(child.pid);
  return c;
}

Captured Capture(Spec spec, std::chrono::milliseconds timeout) {
  spec.out = Sink::Pipe();
  if (!spec.err_to_out) spec.err = Sink::Pipe();
  return Collect(Start(spec), timeout);
}

std::string ExecutablePath() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string();
}

std::string ExecutableDir() {
  const std::string exe = ExecutablePath();
  const auto slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

std::string ShellQuote(const std::vector<std::string>& argv) {
  static const char kPlain[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,";
  std::string out;
  for (const auto& a : argv) {
    if (!out.empty()) out += ' ';
    if (!a.empty() && a.find_first_not_of(kPlain) == std::string::npos) {
      out += a;
      continue;
    }
    out += '\'';
    for (char ch : a) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    out += '\'';
  }
  return out;
}

}  // namespace hexswarm::process
