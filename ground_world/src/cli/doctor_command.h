// ground_world doctor: checks everything each feature needs on this host.
#ifndef HEXSWARM_GROUND_WORLD_CLI_DOCTOR_COMMAND_H_
#define HEXSWARM_GROUND_WORLD_CLI_DOCTOR_COMMAND_H_

#include <CLI/CLI.hpp>

#include "command.h"

namespace hexswarm::cli {

Command MakeDoctorCommand(CLI::App* parent, const Context& context);

}  // namespace hexswarm::cli

#endif  // HEXSWARM_GROUND_WORLD_CLI_DOCTOR_COMMAND_H_
