#include "model/Lighting.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {

LitMaterial litMaterial(const Material& m, const Color& sum) {
  LitMaterial out;
  out.ambient = {std::min(1.0, m.ambient.r * sum.r + m.emission.r),
                 std::min(1.0, m.ambient.g * sum.g + m.emission.g),
                 std::min(1.0, m.ambient.b * sum.b + m.emission.b), 1.0};
  out.specular = m.specular;
  out.shininess = m.shininess;
  return out;
}

Color lightVertex(const Vec3& normal, const Vec3& towardsViewer, const Color& base,
                  const LitMaterial& m, const std::vector<EyeLight>& lights) {
  Color out{m.ambient.r, m.ambient.g, m.ambient.b, base.a};
  for (const EyeLight& l : lights) {
    const double diffuse = std::max(0.0, dot(normal, l.towards));
    if (diffuse <= 0) continue;
    const Vec3 h = add(l.towards, towardsViewer);
    const double hn = norm(h);
    const double nh = hn > 0 ? std::max(0.0, dot(normal, scale(h, 1.0 / hn))) : 0.0;
    const double specular = m.shininess > 0 ? std::pow(nh, m.shininess) : 1.0;
    out.r += l.diffuse.r * base.r * diffuse + l.specular.r * m.specular.r * specular;
    out.g += l.diffuse.g * base.g * diffuse + l.specular.g * m.specular.g * specular;
    out.b += l.diffuse.b * base.b * diffuse + l.specular.b * m.specular.b * specular;
  }
  out.r = std::min(1.0, out.r);
  out.g = std::min(1.0, out.g);
  out.b = std::min(1.0, out.b);
  return out;
}

}  // namespace model
}  // namespace rglvtk
