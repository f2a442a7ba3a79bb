#include "hexswarm/doctor/check.h"

namespace hexswarm::doctor {

const char* ToString(Status status) {
  switch (status) {
    case Status::kOk: return "ok";
    case Status::kMissing: return "missing";
    case Status::kAbsent: return "absent";
    case Status::kNotBuilt: return "not built";
  }
  return "?";
}

std::string Line(const Check& c, bool with_feature) {
  std::string tag;
  switch (c.status) {
    case Status::kOk: tag = "ok      "; break;
    case Status::kMissing: tag = "MISSING "; break;
    case Status::kAbsent: tag = "absent  "; break;
    case Status::kNotBuilt: tag = "not built"; break;
  }
  std::string line = tag + " " + c.name;
  if (with_feature) line += " (" + c.feature + ")";
  if (!c.detail.empty()) line += ": " + c.detail;
  if (c.status == Status::kOk) return line;
  if (!c.package.empty()) line += "; apt-get install " + c.package;
  if (!c.hint.empty()) line += "; " + c.hint;
  return line;
}

}  // namespace hexswarm::doctor
