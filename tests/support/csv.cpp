#include "support/csv.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sf::test {

namespace {

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') cells.back() += '"', ++k;
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

}  // namespace

bool Csv::has(const std::string& column) const { return std::find(columns.begin(), columns.end(), column) != columns.end(); }

std::vector<std::string> Csv::text(const std::string& column) const {
  const auto at = std::find(columns.begin(), columns.end(), column);
  if (at == columns.end()) throw std::runtime_error("no column '" + column + "' in the CSV; its columns: " + joined(columns));
  std::vector<std::string> cells;
  for (const auto& row : rows) cells.push_back(row[size_t(at - columns.begin())]);
  return cells;
}

std::vector<double> Csv::numbers(const std::string& column) const {
  std::vector<double> values;
  for (const auto& cell : text(column)) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0') throw std::runtime_error("column '" + column + "': '" + cell + "' is not a number");
    values.push_back(v);
  }
  return values;
}

Csv parseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (csv.columns.empty() && line[0] == '#') {
      csv.comments.push_back(line.substr(line.rfind("# ", 0) == 0 ? 2 : 1));
    } else if (csv.columns.empty()) {
      csv.columns = splitRow(line);
    } else {
      csv.rows.push_back(splitRow(line));
      if (csv.rows.back().size() != csv.columns.size())
        throw std::runtime_error("CSV row " + std::to_string(csv.rows.size()) + " has " + std::to_string(csv.rows.back().size()) +
                                 " cells for " + std::to_string(csv.columns.size()) + " columns: " + line);
    }
  }
  return csv;
}

Csv readCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  return parseCsv(s.str());
}

}  // namespace sf::test
