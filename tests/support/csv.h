// The CSV files the programs write (stats, benchmarks), read the way a user's script would: by
// column name, never by position, so that two swapped or a missing column cannot pass.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sf::test {

struct Csv {
  std::vector<std::string> comments;  // the '#' lines before the header, without "# "
  std::vector<std::string> columns;   // the header
  std::vector<std::vector<std::string>> rows;

  bool has(const std::string& column) const;
  // Every row's cell in `column`, as text or as numbers. Throws, naming the file's columns, when
  // there is no such column or (numbers) a cell is not a number: the test fails saying so.
  std::vector<std::string> text(const std::string& column) const;
  std::vector<double> numbers(const std::string& column) const;
};

// Parses CSV text: '#' comment lines, then a header, then rows of as many cells (quoted cells,
// with "" for a quote, may hold commas). Throws on a row of the wrong length.
Csv parseCsv(const std::string& text);
// The same for a file (throws when it cannot be read).
Csv readCsv(const std::filesystem::path& path);

}  // namespace sf::test
