// Writing a vector of records to a CSV file, for the subcommands that hand records on (experiment, plot).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "exit_status.hpp"
#include "lgmd/core/record.hpp"
#include "lgmd/io/record_format.hpp"

namespace lgmd::cli {

/// Writes `records` to `path` as the CSV of `lgmd detect`, header first. Throws ExitStatus 1 when the
/// file cannot be created, std::runtime_error when writing fails.
inline void write_records_csv(const std::string& path, const std::vector<Record>& records) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw ExitStatus(1, path + ": cannot create");
  }
  {
    io::RecordWriter writer(file, io::RecordFormat::csv);
    for (const Record& r : records) {
      writer.write(r);
    }
    writer.flush();
  }
  std::fclose(file);
}

}  // namespace lgmd::cli
