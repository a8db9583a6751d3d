#include "vtk/MouseModeHandler.h"

#include <algorithm>
#include <exception>
#include <string>

#include "base/Messages.h"

namespace rglvtk {
namespace vtk {

using model::MouseMode;

namespace {

bool movesCamera(MouseMode m) {
  switch (m) {
    case MouseMode::Trackball:
    case MouseMode::XAxis:
    case MouseMode::YAxis:
    case MouseMode::ZAxis:
    case MouseMode::Polar:
    case MouseMode::Zoom:
    case MouseMode::Fov:
      return true;
    default:
      return false;
  }
}

}  // namespace

MouseModeHandler::Local MouseModeHandler::local(int id, int x, int y) const {
  const model::PixelRect r = nav_.pixelViewport(id);
  Local out;
  out.width = std::max(r.width, 1);
  out.height = std::max(r.height, 1);
  // VTK counts rows from the bottom starting at 0 for the last row; rgl
  // (height - y from the top) at 1: one more, so that callbacks get the
  // pixel's row from the top as X reports it.
  out.x = std::clamp(x - r.x, 0, out.width - 1);
  out.y = std::clamp(y - r.y + 1, 0, out.height);
  return out;
}

bool MouseModeHandler::interactive(int id) const {
  return id != 0 && nav_.viewpoint && nav_.viewpoint(id).interactive;
}

void MouseModeHandler::apply(int id, const model::Viewpoint& vp) {
  if (nav_.setViewpoint) nav_.setViewpoint(id, vp);
}

bool MouseModeHandler::press(int button, int x, int y) {
  if (!nav_.modeOf || !nav_.subsceneAt) return false;
  if (button_ != 0) return true;  // a second button during a drag: ignored
  const int id = nav_.subsceneAt(x, y);
  if (id == 0) return false;
  const MouseMode mode = nav_.modeOf(id, button);
  if (mode == MouseMode::Navigate) return false;
  // A press with one of rgl's modes is ours even where nothing happens, so
  // that its release and motion do not reach the style half-way.
  button_ = button;
  target_ = id;
  mode_ = interactive(id) ? mode : MouseMode::Nothing;
  begin(id, button, mode_, x, y);
  return true;
}

void MouseModeHandler::begin(int id, int button, MouseMode mode, int x, int y) {
  const Local p = local(id, x, y);
  if (movesCamera(mode)) {
    drag_ = model::CameraDrag{};
    drag_.mode = mode;
    drag_.width = p.width;
    drag_.height = p.height;
    drag_.startX = drag_.lastX = p.x;
    drag_.startY = drag_.lastY = p.y;
    drag_.start = nav_.viewpoint(id);
    const auto& pos = polar_[id];
    drag_.polarTheta = drag_.polarThetaNow = pos.first;
    drag_.polarPhi = drag_.polarPhiNow = pos.second;
  } else if (mode == MouseMode::Selecting) {
    bandX_ = static_cast<double>(p.x) / p.width;
    bandY_ = static_cast<double>(p.y) / p.height;
    if (nav_.selection) nav_.selection(id, 0, bandX_, bandY_);
    if (band) band(id, true, bandX_, bandY_, bandX_, bandY_);
  } else if (mode == MouseMode::User) {
    if (nav_.userEvent) nav_.userEvent(id, button, kUserBegin, p.x, p.height - p.y, 0);
  }
}

void MouseModeHandler::update(int x, int y) {
  const Local p = local(target_, x, y);
  if (movesCamera(mode_)) {
    apply(target_, model::dragTo(drag_, nav_.viewpoint(target_), p.x, p.y));
  } else if (mode_ == MouseMode::Selecting) {
    const double fx = static_cast<double>(p.x) / p.width;
    const double fy = static_cast<double>(p.y) / p.height;
    if (nav_.selection) nav_.selection(target_, 1, fx, fy);
    if (band) band(target_, true, bandX_, bandY_, fx, fy);
  } else if (mode_ == MouseMode::User) {
    if (nav_.userEvent) nav_.userEvent(target_, button_, kUserUpdate, p.x, p.height - p.y, 0);
  }
}

void MouseModeHandler::end() {
  if (mode_ == MouseMode::Polar) polar_[target_] = {drag_.polarThetaNow, drag_.polarPhiNow};
  if (mode_ == MouseMode::Selecting) {
    if (nav_.selection) nav_.selection(target_, 2, 0.0, 0.0);
    if (band) band(target_, false, 0, 0, 0, 0);
  } else if (mode_ == MouseMode::User) {
    if (nav_.userEvent) nav_.userEvent(target_, button_, kUserEnd, 0, 0, 0);
  }
  button_ = 0;
  target_ = 0;
  mode_ = MouseMode::Nothing;
}

bool MouseModeHandler::move(int x, int y) {
  if (button_ != 0) {
    update(x, y);
    return true;
  }
  // No button down: rgl's button 0, for "user" callbacks only. The motion
  // still reaches the style (it may be dragging with its own navigation).
  if (!nav_.modeOf || !nav_.subsceneAt) return false;
  const int id = nav_.subsceneAt(x, y);
  if (id == 0 || !interactive(id) || nav_.modeOf(id, 0) != MouseMode::User) {
    hover_ = 0;
    return false;
  }
  const Local p = local(id, x, y);
  if (nav_.userEvent) {
    if (hover_ != id) nav_.userEvent(id, 0, kUserBegin, p.x, p.height - p.y, 0);
    nav_.userEvent(id, 0, kUserUpdate, p.x, p.height - p.y, 0);
  }
  hover_ = id;
  return false;
}

bool MouseModeHandler::release(int button, int, int) {
  if (button_ == 0) return false;
  if (button == button_) end();
  return true;
}

bool MouseModeHandler::wheel(bool away, int x, int y) {
  if (!nav_.modeOf || !nav_.subsceneAt) return false;
  if (button_ != 0) return true;
  const int id = nav_.subsceneAt(x, y);
  if (id == 0) return false;
  const MouseMode mode = nav_.modeOf(id, 4);
  if (mode == MouseMode::Navigate) return false;
  if (!interactive(id)) return true;
  if (mode == MouseMode::Pull || mode == MouseMode::Push) {
    apply(id, model::wheelZoom(nav_.viewpoint(id), mode, away));
  } else if (mode == MouseMode::User) {
    // At the viewport's centre: rgl's wheel-as-drag callbacks start there.
    const model::PixelRect r = nav_.pixelViewport(id);
    if (nav_.userEvent) nav_.userEvent(id, 4, kUserWheel, r.width / 2, r.height / 2, away ? 1 : 2);
  } else if (movesCamera(mode)) {
    // rgl turns a wheel click of a drag mode into a 10 pixel drag from the
    // centre of the viewport, up when pushed away.
    const model::PixelRect r = nav_.pixelViewport(id);
    const int cx = r.x + r.width / 2;
    const int cy = r.y + r.height / 2;
    button_ = 4;
    target_ = id;
    mode_ = mode;
    begin(id, 4, mode, cx, cy);
    update(cx, cy + (away ? 10 : -10));
    end();
  }
  return true;
}

void MouseModeHandler::escape() {
  if (nav_.selection) nav_.selection(target_, 3, 0.0, 0.0);
  if (mode_ == MouseMode::Selecting) {
    if (band) band(target_, false, 0, 0, 0, 0);
    button_ = 0;
    target_ = 0;
    mode_ = MouseMode::Nothing;
  }
}

}  // namespace vtk
}  // namespace rglvtk
