// Reading the programs' qoi.csv files back, and resampling one series onto another's times.
#include "fsi/postprocess/qoi_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::postprocess {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos)
    return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

const std::vector<double>& QoiTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::ostringstream have;
    for (const auto& n : names) have << (&n == &names.front() ? "" : ", ") << n;
    FSI_FAIL(file.string() << ": no column '" << name << "' (columns: " << have.str() << ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

bool QoiTable::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

QoiTable read_qoi_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  FSI_CHECK(in, file.string() << ": cannot open the time series (expected a qoi.csv with a header "
                                 "row, written by the program's run)");
  QoiTable table;
  table.file = file;
  std::string line;
  std::size_t line_number = 0;
  bool header = false;
  while (!header && std::getline(in, line)) {
    ++line_number;
    header = !trimmed(line).empty() && line.front() != '#';
  }
  FSI_CHECK(header,
            file.string() << ":" << line_number + 1 << ": empty file (expected a header row)");
  for (const auto& name : split_csv_line(line)) table.names.push_back(trimmed(name));
  table.columns.resize(table.names.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty() || line.front() == '#')
      continue;
    const auto fields = split_csv_line(line);
    FSI_CHECK(fields.size() == table.names.size(),
              file.string() << ":" << line_number << ": " << fields.size() << " fields, expected "
                            << table.names.size() << " (one per header column)");
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const std::string text = trimmed(fields[j]);
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(text.c_str(), &end);
      FSI_CHECK(!text.empty() && end == text.c_str() + text.size() && errno != ERANGE,
                file.string() << ":" << line_number << ": column '" << table.names[j] << "' holds '"
                              << text << "', expected a number");
      table.columns[j].push_back(value);
    }
  }
  return table;
}

std::vector<double> resample(std::span<const double> t, std::span<const double> y,
                             std::span<const double> at) {
  FSI_ASSERT(t.size() == y.size() && !t.empty(),
             "resample: " << t.size() << " times, " << y.size() << " values");
  std::vector<double> out(at.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (at[i] <= t.front()) {
      out[i] = y.front();
      continue;
    }
    if (at[i] >= t.back()) {
      out[i] = y.back();
      continue;
    }
    // `at` is usually increasing: continue the search from the last interval.
    if (k >= t.size() - 1 || t[k] > at[i])
      k = 0;
    while (t[k + 1] < at[i]) ++k;
    const double s = (at[i] - t[k]) / (t[k + 1] - t[k]);
    out[i] = (1.0 - s) * y[k] + s * y[k + 1];
  }
  return out;
}

}  // namespace fsi::postprocess
