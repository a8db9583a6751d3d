#include "vtk/DrawStateActor.h"

#include <vtkHardwareSelector.h>
#include <vtkInformation.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace rglvtk {
namespace vtk {
namespace {

GLenum depthFunction(model::DepthTest t) {
  switch (t) {
    case model::DepthTest::NeverPass: return GL_NEVER;
    case model::DepthTest::Less: return GL_LESS;
    case model::DepthTest::Equal: return GL_EQUAL;
    case model::DepthTest::LEqual: return GL_LEQUAL;
    case model::DepthTest::Greater: return GL_GREATER;
    case model::DepthTest::NotEqual: return GL_NOTEQUAL;
    case model::DepthTest::GEqual: return GL_GEQUAL;
    case model::DepthTest::AlwaysPass: return GL_ALWAYS;
  }
  return GL_LESS;
}

GLenum blendFactor(model::BlendFactor f) {
  using model::BlendFactor;
  switch (f) {
    case BlendFactor::Zero: return GL_ZERO;
    case BlendFactor::One: return GL_ONE;
    case BlendFactor::SrcColor: return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor: return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor: return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor: return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha: return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha: return GL_ONE_MINUS_DST_ALPHA;
    case BlendFactor::ConstantColor: return GL_CONSTANT_COLOR;
    case BlendFactor::OneMinusConstantColor: return GL_ONE_MINUS_CONSTANT_COLOR;
    case BlendFactor::ConstantAlpha: return GL_CONSTANT_ALPHA;
    case BlendFactor::OneMinusConstantAlpha: return GL_ONE_MINUS_CONSTANT_ALPHA;
    case BlendFactor::SrcAlphaSaturate: return GL_SRC_ALPHA_SATURATE;
  }
  return GL_SRC_ALPHA;
}

}  // namespace

vtkStandardNewMacro(DrawStateActor);

void DrawStateActor::Render(vtkRenderer* renderer, vtkMapper* mapper) {
  auto* gl = vtkOpenGLRenderer::SafeDownCast(renderer);
  if (gl == nullptr || state_.isDefault()) {
    Superclass::Render(renderer, mapper);
    return;
  }
  vtkOpenGLState* st = gl->GetState();
  vtkOpenGLState::ScopedglDepthMask maskSaver(st);
  vtkOpenGLState::ScopedglDepthFunc funcSaver(st);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendSaver(st);
  const bool opaque = !IsRenderingTranslucentPolygonalGeometry();
  // Picking renders ids: it needs every prop's depth as VTK writes it.
  const bool picking = renderer->GetSelector() != nullptr;
  // As rgl 1.0.1 draws (Material::beginUse sets glDepthMask(depth_mask) after
  // its translucent pass turned depth writes off): a translucent shape
  // stores its depth unless depth_mask = FALSE; opaque ones store it all the
  // same. VTK's own translucent drawing writes no depth, but a pass that
  // needs its own mask says so with GLDepthMaskOverride (the depth peels
  // write it): that pass's choice stands, and depth_mask = FALSE still
  // keeps the shape out.
  bool mask = opaque || picking;
  vtkInformation* keys = GetPropertyKeys();
  if (!mask) {
    const bool overridden = keys != nullptr && keys->Has(vtkOpenGLActor::GLDepthMaskOverride());
    mask = state_.depthMask &&
           (!overridden || keys->Get(vtkOpenGLActor::GLDepthMaskOverride()) == 1);
  }
  if (!picking) {
    st->vtkglDepthFunc(depthFunction(state_.depthTest));
    if (!opaque && !state_.defaultBlend()) {
      // The colour's factors are the material's; alpha keeps VTK's (the
      // PNGs are written without it).
      st->vtkglBlendFuncSeparate(blendFactor(state_.blendSource),
                                 blendFactor(state_.blendDestination), GL_ONE,
                                 GL_ONE_MINUS_SRC_ALPHA);
    }
  }
  st->vtkglDepthMask(mask ? GL_TRUE : GL_FALSE);
  // OpenGL's own polygon offset, not VTK's: VTK 9.1's coincident topology
  // (vtkMapper::SetRelativeCoincidentTopologyPolygonOffsetParameters) only
  // acts while the process-wide mode is VTK_RESOLVE_POLYGON_OFFSET, and its
  // shader then adds units/65000 to gl_FragDepth and drops the factor, so it
  // cannot draw rgl's glPolygonOffset(factor, units), whose factor term (the
  // face's depth slope) is what keeps a grid on a steep surface visible. VTK
  // itself never enables GL_POLYGON_OFFSET_FILL, so the state goes through
  // its vtkOpenGLState (which passes the capability on uncached) and nothing
  // it caches is out of step. The units are the depth buffer's smallest
  // steps: VTK's offscreen buffers hold 32 bits, and so does the GL rgl's
  // reference pictures come from (units of -1e7 move a face less there than
  // 1e-3 of the depth range).
  const bool offset = state_.offsetFactor != 0 || state_.offsetUnits != 0;
  if (offset) {
    st->vtkglEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(static_cast<GLfloat>(state_.offsetFactor),
                    static_cast<GLfloat>(state_.offsetUnits));
  }
  mapper->Render(renderer, this);
  if (offset) {
    glPolygonOffset(0, 0);
    st->vtkglDisable(GL_POLYGON_OFFSET_FILL);
  }
}

vtkSmartPointer<vtkActor> makeActor(const model::DrawState& state) {
  if (state.isDefault()) return vtkSmartPointer<vtkActor>::New();
  auto actor = vtkSmartPointer<DrawStateActor>::New();
  actor->setDrawState(state);
  return actor;
}

}  // namespace vtk
}  // namespace rglvtk
