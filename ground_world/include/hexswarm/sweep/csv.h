// CSV fields as RFC 4180 writes them: a field holding a comma, a double quote
// or a line break is quoted, and a quote inside doubled. The sweep's files
// and Python's csv module (the plots) read each other through it.
#ifndef HEXSWARM_SWEEP_CSV_H_
#define HEXSWARM_SWEEP_CSV_H_

#include <optional>
#include <string>
#include <vector>

namespace hexswarm::sweep {

// One field, quoted if it must be.
std::string CsvField(const std::string& value);
// The fields joined into one record (no line end).
std::string CsvRecord(const std::vector<std::string>& fields);
// The fields of one record (without its line end); nullopt if a quoted
// field is not closed or a quote is followed by something else than a
// comma or the end.
std::optional<std::vector<std::string>> ParseCsvRecord(const std::string& record);

}  // namespace hexswarm::sweep

#endif  // HEXSWARM_SWEEP_CSV_H_
