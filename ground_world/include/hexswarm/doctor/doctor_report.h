// How `ground_world doctor` prints its checks: grouped by feature for a
// person, or as JSON for a machine.
#ifndef HEXSWARM_DOCTOR_DOCTOR_REPORT_H_
#define HEXSWARM_DOCTOR_DOCTOR_REPORT_H_

#include <string>
#include <vector>

#include "hexswarm/doctor/check.h"

namespace hexswarm::doctor {

// One heading per feature, one line per check, and a last line that counts
// what is missing (and the packages that bring it, as one apt-get line).
std::string TextReport(const std::vector<Check>& checks);
// {"missing": N, "packages": [...], "checks": [{feature, name, status,
// detail, package, hint}, ...]}
std::string JsonReport(const std::vector<Check>& checks);

}  // namespace hexswarm::doctor

#endif  // HEXSWARM_DOCTOR_DOCTOR_REPORT_H_
