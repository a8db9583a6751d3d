#include "vtk/ShadingCode.h"

#include <algorithm>

namespace rglvtk {
namespace vtk {

std::string specularCode(const std::vector<bool>& positional, bool separate) {
  std::string code =
      "  vec3 rglSeparateSpecular = vec3(0.0);\n"
      "  {\n"
      "    vec3 rglSpecular = vec3(0.0);\n"
      "    float rglNL;\n";
  const bool anyPositional =
      std::find(positional.begin(), positional.end(), true) != positional.end();
  if (anyPositional) code += "    vec3 rglL;\n";
  for (std::size_t i = 0; i < positional.size(); ++i) {
    const std::string n = std::to_string(i);
    if (positional[i]) {
      // Towards the light from this fragment; no attenuation (SPEC 5).
      code += "    rglL = normalize(lightPositionVC" + n + " - vertexVC.xyz);\n"
              "    rglNL = dot(normalVCVSOutput, rglL);\n"
              "    if (rglNL > 0.0) {\n"
              "      float rglNH = max(0.0, dot(normalVCVSOutput,\n"
              "                                 normalize(vec3(0.0, 0.0, 1.0) + rglL)));\n";
    } else {
      code += "    rglNL = dot(normalVCVSOutput, -lightDirectionVC" + n + ");\n"
              "    if (rglNL > 0.0) {\n"
              "      float rglNH = max(0.0, dot(normalVCVSOutput,\n"
              "                                 normalize(vec3(0.0, 0.0, 1.0) - lightDirectionVC" +
              n + ")));\n";
    }
    // OpenGL takes 0^0 as 1: shininess 0 is a uniform highlight.
    code += "      rglSpecular += (specularPower > 0.0 ? pow(rglNH, specularPower) : 1.0) *\n"
            "                     rglLightSpecular" + n + ";\n"
            "    }\n";
  }
  code += separate ? "    rglSeparateSpecular = rglSpecular * specularColor;\n"
                    "    gl_FragData[0].rgb = ambientColor + diffuse;\n"
                  : "    gl_FragData[0].rgb = ambientColor + diffuse + rglSpecular * specularColor;\n";
  code += "  }\n";
  return code;
}

std::string fogCode(model::FogType type) {
  if (type == model::FogType::NoFog) return std::string();
  // The factor's formula per type, as model::fogFactor() has it with
  // rho = 1 / far.
  std::string factor;
  switch (type) {
    case model::FogType::Linear: factor = "(rglFogFar - rglZ) / (rglFogFar - rglFogNear)"; break;
    case model::FogType::Exp: factor = "exp(-rglZ / rglFogFar)"; break;
    default: factor = "exp(-(rglZ / rglFogFar) * (rglZ / rglFogFar))"; break;
  }
  return "  {\n"
         "    float rglZ = rglFogOrtho > 0.5 ? mix(rglFogNear, rglFogFar, gl_FragCoord.z)\n"
         "                                   : 1.0 / gl_FragCoord.w;\n"
         "    float rglF = " + factor + ";\n"
         "    gl_FragData[0].rgb = mix(rglFogColor, gl_FragData[0].rgb, clamp(rglF, 0.0, 1.0));\n"
         "  }\n";
}

}  // namespace vtk
}  // namespace rglvtk
