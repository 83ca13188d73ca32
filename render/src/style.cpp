#include "wfsim/render/style.hpp"

#include <cctype>
#include <cmath>

namespace wfsim::render {
namespace {

Rgba fromHsv(double h, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h / 60.0, 6.0);
  const double x = c * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  if (hp < 1) {
    r = c, g = x;
  } else if (hp < 2) {
    r = x, g = c;
  } else if (hp < 3) {
    g = c, b = x;
  } else if (hp < 4) {
    g = x, b = c;
  } else if (hp < 5) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const double m = v - c;
  auto byte = [m](double u) { return static_cast<std::uint8_t>(std::lround((u + m) * 255.0)); };
  return {byte(r), byte(g), byte(b), 255};
}

}  // namespace

Rgba robotColor(int i) {
  constexpr double kGolden = 0.6180339887498949;
  const double u = std::fmod(0.11 + i * kGolden, 1.0);
  // Hues 40..320 degrees: the red band around 0 is left to contacts.
  const double hue = 40.0 + 280.0 * u;
  const double saturation = (i % 3 == 0) ? 0.80 : (i % 3 == 1 ? 0.60 : 0.70);
  const double value = (i % 2 == 0) ? 0.92 : 0.76;
  return fromHsv(hue, saturation, value);
}

std::string robotLabel(const std::string& name, int index) {
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits < name.size()) return name.substr(digits);
  if (name.empty()) return std::to_string(index);
  return name.substr(0, 8);
}

}  // namespace wfsim::render
