#include "solver/io/vtk_reader.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include "solver/common/errors.hpp"

namespace pcrit {

Vec3List read_vtp_points_m(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read file '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](const std::string& why) { return InputError("'" + path + "': " + why); };
  const std::size_t points = text.find("<Points>");
  if (points == std::string::npos) throw fail("no <Points> element");
  const std::size_t open = text.find("<DataArray", points);
  const std::size_t begin = open == std::string::npos ? open : text.find('>', open);
  const std::size_t end = begin == std::string::npos ? begin : text.find("</DataArray>", begin);
  if (end == std::string::npos) throw fail("no DataArray in <Points>");
  if (text.substr(open, begin - open).find("format=\"ascii\"") == std::string::npos)
    throw fail("the points are not ASCII");
  std::istringstream values(text.substr(begin + 1, end - begin - 1));
  Vec3List x;
  double a = 0, b = 0, c = 0;
  while (values >> a >> b >> c) x.emplace_back(a, b, c);
  values.clear();
  std::string rest;
  if (values >> rest) throw fail("a point coordinate is not a number: '" + rest + "'");
  if (x.empty()) throw fail("no points");
  return x;
}

}  // namespace pcrit
