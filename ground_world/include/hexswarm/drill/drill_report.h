// A drill's result as JSON and as a table.
#ifndef HEXSWARM_DRILL_DRILL_REPORT_H_
#define HEXSWARM_DRILL_DRILL_REPORT_H_

#include <string>

#include <nlohmann/json.hpp>

#include "hexswarm/drill/drill_runner.h"

namespace hexswarm::drill {

nlohmann::json ResultToJson(const DrillResult& result);
std::string ResultTable(const DrillResult& result);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_DRILL_REPORT_H_
