#include "hexswarm/scenario/input_file.h"

#include <sys/stat.h>

#include <fstream>

#include "hexswarm/core/errors.h"

namespace hexswarm {

std::string ReadInputFile(const std::string& path, const std::string& key,
                          std::uintmax_t max_bytes) {
  const std::string allowed =
      "a readable regular file of at most " + std::to_string(max_bytes) + " bytes";
  const std::string shown = "'" + path + "'";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(key, shown + " (not found)", allowed);
  if (!S_ISREG(st.st_mode)) throw ConfigError(key, shown + " (not a regular file)", allowed);
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw ConfigError(key, shown + " (" + std::to_string(st.st_size) + " bytes)", allowed);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(key, shown + " (cannot be opened)", allowed);
  // Read at most one byte past the bound: the file may grow after stat.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= max_bytes && in.read(chunk, sizeof chunk).gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw ConfigError(key, shown + " (read error)", allowed);
  if (text.size() > max_bytes) throw ConfigError(key, shown + " (grew past the bound)", allowed);
  return text;
}

}  // namespace hexswarm
