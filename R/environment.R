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
