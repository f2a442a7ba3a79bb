#include "hexswarm/sweep/csv.h"

namespace hexswarm::sweep {

std::string CsvField(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvRecord(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + CsvField(fields[i]);
  return out;
}

std::optional<std::vector<std::string>> ParseCsvRecord(const std::string& record) {
  std::vector<std::string> fields(1);
  std::size_t i = 0;
  while (i < record.size()) {
    const char c = record[i];
    if (c == ',') {
      fields.emplace_back();
      ++i;
    } else if (c == '"' && fields.back().empty()) {  // a quoted field
      for (++i;; ++i) {
        if (i >= record.size()) return std::nullopt;  // not closed
        if (record[i] != '"') {
          fields.back() += record[i];
        } else if (i + 1 < record.size() && record[i + 1] == '"') {
          fields.back() += '"';
          ++i;
        } else {
          break;
        }
      }
      ++i;  // the closing quote
      if (i < record.size() && record[i] != ',') return std::nullopt;
    } else {
      fields.back() += c;
      ++i;
    }
  }
  return fields;
}

}  // namespace hexswarm::sweep
