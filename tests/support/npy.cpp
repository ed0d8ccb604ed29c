#include "support/npy.h"

#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sf::test {

Npy loadNpy(const std::filesystem::path& path) {
  auto fail = [&](const std::string& why) { return std::runtime_error(path.string() + ": " + why); };
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const std::string bytes = s.str();
  // "\x93NUMPY", major and minor version, little-endian uint16 header length (version 1.0).
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) throw fail("not a .npy file");
  if (bytes[6] != 1) throw fail("version " + std::to_string(int(bytes[6])) + ", this reader knows 1.0");
  const size_t headerLength = size_t(uint8_t(bytes[8])) | size_t(uint8_t(bytes[9])) << 8;
  if (bytes.size() < 10 + headerLength) throw fail("shorter than its header");
  const std::string header = bytes.substr(10, headerLength);

  Npy npy;
  std::smatch m;
  if (!std::regex_search(header, m, std::regex(R"('descr'\s*:\s*'([^']*)')"))) throw fail("no 'descr' in " + header);
  npy.descr = m[1];
  if (!std::regex_search(header, m, std::regex(R"('fortran_order'\s*:\s*(True|False))"))) throw fail("no 'fortran_order' in " + header);
  npy.fortranOrder = m[1] == "True";
  if (!std::regex_search(header, m, std::regex(R"('shape'\s*:\s*\(([^)]*)\))"))) throw fail("no 'shape' in " + header);
  const std::string dims = m[1];
  const std::regex number(R"(\d+)");
  for (std::sregex_iterator it(dims.begin(), dims.end(), number), end; it != end; ++it)
    npy.shape.push_back(std::stoul(it->str()));

  if (npy.descr != "<f4") throw fail("descr '" + npy.descr + "', this reader knows float32 ('<f4') only");
  size_t count = 1;
  for (size_t d : npy.shape) count *= d;
  const size_t start = 10 + headerLength;
  if (bytes.size() - start != count * 4)
    throw fail(std::to_string(bytes.size() - start) + " data bytes for a shape of " + std::to_string(count) + " float32 values");
  npy.data.resize(count);
  std::memcpy(npy.data.data(), bytes.data() + start, count * 4);  // the machines this runs on are little-endian
  return npy;
}

}  // namespace sf::test
