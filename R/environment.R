#' Set the viewpoint
#'
#' The viewer orbits the bounding sphere of the data (centre: the middle of
#' the data's bounding box; radius: half its diagonal) and always looks at
#' its centre. `theta` is the azimuth, `phi` the elevation above the x-z
#' plane: the viewer sits at the direction `(0, 0, 1)` rotated by `-phi`
#' about the x axis, then by `theta` about the y axis. The view-up follows
#' the same rotation, so the poles `phi = +-90` are well defined.
#'
#' With `a = fov / 2`, the viewer is at distance `d = r / sin(a)` from the
#' centre; the near and far planes are `d - r` and `d + r`. `zoom` divides the
#' extent of the view by `1 + 9 * zoom`: `zoom = 1` magnifies ten times.
#' `fov = 0` is an orthographic projection enclosing the same sphere. An
#' empty scene shows the unit sphere around the origin; a scene of one point
#' a small sphere around it.
#'
#' @param theta Azimuth in degrees, any value.
#' @param phi Elevation in degrees, clamped to \[-90, 90\] with a warning.
#' @param fov Field of view in degrees, clamped to \[0, 179\] with a warning.
#' @param zoom Zoom factor, clamped to \[0, 1\] with a warning.
#' @param interactive Whether the mouse may change the viewpoint.
#' @return The id of the new viewpoint, invisibly. [rgl.scene()] reports the
#'   viewpoint and the camera that follows from it.
#' @examples
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' rgl.points(rnorm(100), rnorm(100), rnorm(100), lit = FALSE)
#' rgl.viewpoint(theta = 45, phi = 30, fov = 40)
#' rgl.scene()$camera$position
#' rgl.viewpoint(phi = 90)   # straight from above
#' rgl.viewpoint(fov = 0)    # orthographic
#' rgl.close()
#' @export
rgl.viewpoint <- function(theta = 0, phi = 15, fov = 60, zoom = 0, interactive = TRUE) {
  theta <- check_number(theta, "theta")
  phi <- clamp_with_warning(check_number(phi, "phi"), "phi", -90, 90)
  fov <- clamp_with_warning(check_number(fov, "fov"), "fov", 0, 179)
  zoom <- clamp_with_warning(check_number(zoom, "zoom"), "zoom", 0, 1)
  interactive <- check_flag(interactive, "interactive")
  ensure_device()
  invisible(vtk_call(rglvtk_viewpoint_set, theta, phi, fov, zoom, interactive))
}

#' Add a light
#'
#' Adds a directional light to the current device's scene (a device is
#' opened if none is). Its direction is that of a viewer at (`theta`, `phi`)
#' on the viewpoint's orbit: `(0, 0, 1)` rotated by `-phi` about the
#' x axis, then by `theta` about the y axis. A scene holds at most 8 lights; a
#' new device has one, with the default arguments. Lighting is two-sided and
#' there is no global ambient light.
#'
#' @param theta,phi Direction towards the light, in degrees; `phi` outside
#'   \[-90, 90\] is clamped with a warning.
#' @param viewpoint.rel `FALSE`: the light is fixed in the scene; `TRUE`: it
#'   moves with the viewer (the direction is relative to the camera).
#' @param ambient,diffuse,specular Single colours of the light's components,
#'   multiplying the material's. (VTK colours the diffuse and specular terms
#'   alike with `diffuse`.)
#' @return The id of the new light, invisibly.
#' @seealso [rgl.pop()] with `type = "lights"`
#' @examples
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' rgl.clear("lights")
#' rgl.light(theta = 45, phi = 30, diffuse = "orange")
#' rgl.ids("lights")
#' rgl.close()
#' @export
rgl.light <- function(theta = 0, phi = 0, viewpoint.rel = FALSE, ambient = "#FFFFFF",
                      diffuse = "#FFFFFF", specular = "#FFFFFF") {
  theta <- check_number(theta, "theta")
  phi <- clamp_with_warning(check_number(phi, "phi"), "phi", -90, 90)
  viewpoint.rel <- check_flag(viewpoint.rel, "viewpoint.rel")
  ambient <- check_colors(ambient, "ambient", single = TRUE)[, 1]
  diffuse <- check_colors(diffuse, "diffuse", single = TRUE)[, 1]
  specular <- check_colors(specular, "specular", single = TRUE)[, 1]
  ensure_device()
  invisible(vtk_call(rglvtk_light_add, theta, phi, viewpoint.rel, ambient, diffuse, specular))
}
