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

Color lightPoint(const Vec3& at, const Vec3& normal, const Vec3& towardsViewer, const Color& base,
                 const LitMaterial& m, const std::vector<EyeLight>& lights) {
  Color out{m.ambient.r, m.ambient.g, m.ambient.b, base.a};
  for (const EyeLight& l : lights) {
    Vec3 towards = l.towards;
    if (l.positional) {
      const Vec3 d = sub(l.position, at);
      const double n = norm(d);
      // A light at the point itself lights it from no direction.
      if (!(n > 0)) continue;
      towards = scale(d, 1.0 / n);
    }
    const double diffuse = std::max(0.0, dot(normal, towards));
    if (diffuse <= 0) continue;
    const Vec3 h = add(towards, towardsViewer);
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

Color lightVertex(const Vec3& normal, const Vec3& towardsViewer, const Color& base,
                  const LitMaterial& m, const std::vector<EyeLight>& lights) {
  return lightPoint({0, 0, 0}, normal, towardsViewer, base, m, lights);
}

}  // namespace model
}  // namespace rglvtk
