#include "solver/sweep/sweep_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/common/errors.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit {

namespace {
double parse_number(const std::string& text, const std::string& axis) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw InputError("--grid axis '" + axis + "': '" + text + "' is not a number");
  }
}

const NumericField& find_field(const std::string& key, const std::string& axis) {
  for (const auto& f : numeric_fields())
    if (f.key == key) return f;
  throw InputError("--grid axis '" + axis + "': unknown scene key '" + key + "'");
}
}  // namespace

std::vector<GridAxis> parse_grid(const std::string& spec) {
  std::vector<GridAxis> axes;
  std::istringstream in(spec);
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == token.size())
      throw InputError("--grid axis '" + token + "' must look like key=v1,v2 or key=start:stop:step");
    std::string key = token.substr(0, eq);
    std::replace(key.begin(), key.end(), '_', '-');
    const NumericField& field = find_field(key, token);
    for (const auto& a : axes)
      if (a.key == key) throw InputError("--grid axis '" + token + "': key '" + key + "' given twice");
    const std::string rhs = token.substr(eq + 1);
    GridAxis axis{key, {}};
    if (rhs.find(':') != std::string::npos) {
      std::vector<std::string> parts;
      std::stringstream ps(rhs);
      std::string p;
      while (std::getline(ps, p, ':')) parts.push_back(p);
      if (parts.size() != 3) throw InputError("--grid axis '" + token + "': a range is start:stop:step");
      const double a = parse_number(parts[0], token), b = parse_number(parts[1], token),
                   s = parse_number(parts[2], token);
      if (!(s > 0) || b < a) throw InputError("--grid axis '" + token + "': need step > 0 and stop ≥ start");
      const int n = static_cast<int>(std::floor((b - a) / s + 0.5)) + 1;
      if (n > 10000) throw InputError("--grid axis '" + token + "': more than 10000 values");
      for (int i = 0; i < n; ++i) axis.values.push_back(a + i * s);
    } else {
      std::stringstream vs(rhs);
      std::string v;
      while (std::getline(vs, v, ',')) axis.values.push_back(parse_number(v, token));
    }
    for (double v : axis.values)
      if (v < field.lo || v > field.hi)
        throw InputError("--grid axis '" + token + "': value " + std::to_string(v) + " of --" + key +
                         " is outside the allowed range [" + std::to_string(field.lo) + ", " +
                         std::to_string(field.hi) + "]");
    axes.push_back(std::move(axis));
  }
  if (axes.empty()) throw InputError("--grid is empty: give at least one axis, e.g. \"w_um=1.8:3.0:0.3\"");
  return axes;
}

std::vector<GridPoint> expand_grid(const Scene& base, const std::vector<GridAxis>& axes) {
  std::vector<GridPoint> points{{base, {}}};
  for (const auto& axis : axes) {
    const NumericField& field = find_field(axis.key, axis.key);
    std::vector<GridPoint> next;
    for (const auto& p : points)
      for (double v : axis.values) {
        GridPoint q = p;
        field.ref(q.scene) = v * field.to_si;
        q.coordinates.emplace_back(axis.key, v);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  return points;
}

}  // namespace pcrit
