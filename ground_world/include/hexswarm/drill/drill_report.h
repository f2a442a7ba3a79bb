// A drill's result as JSON and as a table.
#ifndef HEXSWARM_GROUND_WORLD_DRILL_DRILL_REPORT_H_
#define HEXSWARM_GROUND_WORLD_DRILL_DRILL_REPORT_H_

#include <string>

#include <nlohmann/json.hpp>

#include "drill_runner.h"

namespace hexswarm::drill {

nlohmann::json ResultToJson(const DrillResult& result);
std::string ResultTable(const DrillResult& result);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_GROUND_WORLD_DRILL_DRILL_REPORT_H_
