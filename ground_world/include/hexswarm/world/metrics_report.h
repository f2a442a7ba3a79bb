// How a run's metrics are printed: JSON for programs, a short summary for
// people.
#ifndef HEXSWARM_WORLD_METRICS_REPORT_H_
#define HEXSWARM_WORLD_METRICS_REPORT_H_

#include <string>

#include "hexswarm/world/run_metrics.h"

namespace hexswarm {

// Pretty-printed JSON (indent 2), with the full parameter set under "params".
std::string MetricsToJson(const RunMetrics& m);
// A few lines of plain text.
std::string MetricsSummary(const RunMetrics& m);

}  // namespace hexswarm

#endif  // HEXSWARM_WORLD_METRICS_REPORT_H_
