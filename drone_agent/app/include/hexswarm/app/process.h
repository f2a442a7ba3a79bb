// The one way hexswarm starts and waits for other programs (drills, the
// launcher's agents, the figures' Python, tests): fork and exec with an argv,
// never a shell. In the child every signal is unblocked again (the parent's
// StopToken blocks SIGINT/SIGTERM/SIGHUP), its outputs go where the Spec says,
// and it may join a process group and die with its parent.
#ifndef HEXSWARM_APP_PROCESS_H_
#define HEXSWARM_APP_PROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hexswarm::process {

// Where a child's stdout or stderr goes.
struct Sink {
  enum class Kind { kInherit, kNull, kPipe, kTruncate, kAppend, kStderr };
  Kind kind = Kind::kInherit;
  std::string path;  // kTruncate, kAppend

  static Sink Inherit() { return {}; }
  static Sink Null() { return {Kind::kNull, ""}; }
  static Sink Pipe() { return {Kind::kPipe, ""}; }  // read it from Started
  static Sink Truncate(std::string file) { return {Kind::kTruncate, std::move(file)}; }
  static Sink Append(std::string file) { return {Kind::kAppend, std::move(file)}; }
  // stdout only: to the child's stderr (keeps the parent's stdout its own).
  static Sink ToStderr() { return {Kind::kStderr, ""}; }
};

struct Spec {
  std::vector<std::string> argv;  // argv[0] is looked up on PATH unless it has a '/'
  // Given: written to the child's stdin, which is then closed. Otherwise the
  // child shares the parent's stdin.
  std::optional<std::string> input;
  Sink out;
  Sink err;
  // Merge stderr into stdout (after `out` is set up): err is then ignored.
  bool err_to_out = false;
  // -1: the parent's process group; 0: a new one led by the child; > 0: that one.
  pid_t process_group = -1;
  bool die_with_parent = false;  // SIGKILL when the parent dies (PR_SET_PDEATHSIG)
};

// How a child ended.
struct Status {
  bool exited = false;  // by itself (else killed by `signal`)
  int code = 0;         // when exited
  int signal = 0;       // when killed
  // As a shell reports it: the code, or 128 + the signal.
  int ExitCode() const { return exited ? code : 128 + signal; }
  // "exited with code 3", "killed by signal 9".
  std::string Describe() const;
};

struct Started {
  pid_t pid = -1;
  int out_fd = -1;  // Sink::Pipe: the read end, the caller's to close
  int err_fd = -1;
};

// Throws hexswarm::Error when the child cannot be started; a program that
// cannot be executed ends with code 127.
Started Start(const Spec& spec);
// Reaps pid if it has ended (never blocks).
std::optional<Status> Poll(pid_t pid);
// Waits up to `timeout`; nullopt if it is still running.
std::optional<Status> WaitFor(pid_t pid, std::chrono::milliseconds timeout);
Status Wait(pid_t pid);
// SIGKILL and reap (nothing if pid <= 0).
void Kill(pid_t pid);
// Start and wait: its exit code (Status::ExitCode).
int Run(const Spec& spec);

struct Captured {
  std::optional<Status> status;  // nullopt: killed after the timeout
  std::string out;
  std::string err;
};
// Reads a started child's pipes until it ends, then reaps it; SIGKILLs it
// after `timeout`.
Captured Collect(const Started& child, std::chrono::milliseconds timeout);
// Start with stdout and stderr piped (err_to_out: all in `out`), then Collect.
Captured Capture(Spec spec, std::chrono::milliseconds timeout);

// This program's own path (/proc/self/exe) and its directory ("." if unknown).
std::string ExecutablePath();
std::string ExecutableDir();

// "a b 'c d'": argv as a shell would read it, for logs and messages.
std::string ShellQuote(const std::vector<std::string>& argv);

}  // namespace hexswarm::process

#endif  // HEXSWARM_APP_PROCESS_H_
