// Child processes of the drill runner: started with an argv (no shell), with
// SIGINT/SIGTERM/SIGHUP unblocked in the child even though the runner blocks
// them, stdout/stderr to a log file, and optional text on stdin.
#ifndef HEXSWARM_GROUND_WORLD_DRILL_CHILD_PROCESS_H_
#define HEXSWARM_GROUND_WORLD_DRILL_CHILD_PROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hexswarm::drill {

// Starts argv; returns its pid. Throws hexswarm::Error when it cannot start.
// stdout goes to stdout_path when given, else to log_path with stderr.
pid_t StartChild(const std::vector<std::string>& argv, const std::string& log_path,
                 const std::string& input = "", const std::string& stdout_path = "");
// Runs argv to its end; returns its exit status (128 + signal when killed).
// Output is appended to log_path ("" = discarded).
int RunChild(const std::vector<std::string>& argv, const std::string& input = "",
             const std::string& log_path = "");
// Waits up to `timeout` for pid; returns its status, or nullopt if still running.
std::optional<int> WaitChild(pid_t pid, std::chrono::milliseconds timeout);
// SIGKILL and reap.
void KillChild(pid_t pid);

// "a b 'c d'": argv as a shell would read it, for logs and messages.
std::string ShellQuote(const std::vector<std::string>& argv);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_GROUND_WORLD_DRILL_CHILD_PROCESS_H_
