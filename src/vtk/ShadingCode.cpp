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

VertexLightingCode vertexLightingCode(const std::vector<bool>& positional, bool scalars,
                                      bool flat, bool separate) {
  VertexLightingCode c;
  const std::string q = flat ? "flat " : "";
  c.vertexDeclarations =
      "//VTK::Light::Dec\n" +
      q + "out vec3 rglFront;\n" + q + "out vec3 rglBack;\n" +
      (separate ? q + "out vec3 rglFrontSpecular;\n" + q + "out vec3 rglBackSpecular;\n" : "");
  c.fragmentDeclarations =
      "//VTK::Light::Dec\n" +
      q + "in vec3 rglFront;\n" + q + "in vec3 rglBack;\n" +
      (separate ? q + "in vec3 rglFrontSpecular;\n" + q + "in vec3 rglBackSpecular;\n" : "");
  for (std::size_t i = 0; i < positional.size(); ++i) {
    const std::string n = std::to_string(i);
    // The same uniforms as VTK's fragment shader declares: one per program.
    c.vertexDeclarations += "uniform vec3 lightColor" + n + ";\n";
    c.vertexDeclarations += positional[i] ? "uniform vec3 lightPositionVC" + n + ";\n"
                                          : "uniform vec3 lightDirectionVC" + n + ";\n";
  }
  // One light on one side: OpenGL's diffuse max(0, n.l) and, where n.l > 0,
  // Blinn's (n.h)^shininess with h between the light and the eye (0^0 = 1).
  c.vertexDeclarations +=
      "void rglAddLight(vec3 n, vec3 l, vec3 e, vec3 diffuse, vec3 specular,\n"
      "                 inout vec3 d, inout vec3 s) {\n"
      "  float nl = dot(n, l);\n"
      "  if (nl <= 0.0) return;\n"
      "  d += nl * diffuse;\n"
      "  vec3 h = l + e;\n"
      "  float nh = dot(h, h) > 0.0 ? max(0.0, dot(n, normalize(h))) : 0.0;\n"
      "  s += (rglShininess > 0.0 ? pow(nh, rglShininess) : 1.0) * specular;\n"
      "}\n";
  std::string v =
      "//VTK::Light::Impl\n"
      "  {\n"
      "    vec3 rglN = dot(normalVCVSOutput, normalVCVSOutput) > 0.0 ?\n"
      "                normalize(normalVCVSOutput) : normalVCVSOutput;\n"
      "    vec3 rglP = vertexVCVSOutput.xyz;\n"
      // The local viewer: towards the eye from this vertex.
      "    vec3 rglE = dot(rglP, rglP) > 0.0 ? normalize(-rglP) : vec3(0.0, 0.0, 1.0);\n"
      "    vec3 rglDF = vec3(0.0), rglSF = vec3(0.0), rglDB = vec3(0.0), rglSB = vec3(0.0);\n"
      "    vec3 rglL;\n";
  for (std::size_t i = 0; i < positional.size(); ++i) {
    const std::string n = std::to_string(i);
    if (positional[i]) {
      // Towards the point light, unattenuated; at the light itself no light.
      v += "    rglL = lightPositionVC" + n + " - rglP;\n"
           "    if (dot(rglL, rglL) > 0.0) {\n"
           "      rglL = normalize(rglL);\n";
    } else {
      v += "    rglL = -lightDirectionVC" + n + ";\n"
           "    {\n";
    }
    v += "      rglAddLight(rglN, rglL, rglE, lightColor" + n + ", rglLightSpecular" + n +
         ", rglDF, rglSF);\n"
         "      rglAddLight(-rglN, rglL, rglE, lightColor" + n + ", rglLightSpecular" + n +
         ", rglDB, rglSB);\n"
         "    }\n";
  }
  v += std::string("    vec3 rglBase = ") + (scalars ? "scalarColor.rgb" : "rglBaseColor") + ";\n";
  if (separate) {
    // GL_SEPARATE_SPECULAR_COLOR: the highlight is added after the texture.
    v += "    rglFront = clamp(rglAmbient + rglBase * rglDF, 0.0, 1.0);\n"
         "    rglBack = clamp(rglAmbient + rglBase * rglDB, 0.0, 1.0);\n"
         "    rglFrontSpecular = clamp(rglMaterialSpecular * rglSF, 0.0, 1.0);\n"
         "    rglBackSpecular = clamp(rglMaterialSpecular * rglSB, 0.0, 1.0);\n";
  } else {
    v += "    rglFront = clamp(rglAmbient + rglBase * rglDF + rglMaterialSpecular * rglSF,\n"
         "                     0.0, 1.0);\n"
         "    rglBack = clamp(rglAmbient + rglBase * rglDB + rglMaterialSpecular * rglSB,\n"
         "                    0.0, 1.0);\n";
  }
  v += "  }\n";
  c.vertexImpl = v;
  c.fragmentImpl =
      "  gl_FragData[0] = vec4(gl_FrontFacing ? rglFront : rglBack, opacity);\n";
  if (separate) {
    c.fragmentImpl +=
        "  vec3 rglSeparateSpecular = gl_FrontFacing ? rglFrontSpecular : rglBackSpecular;\n";
  }
  return c;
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
