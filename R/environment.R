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
#' centre; the near and far planes are `d - r` and `d + r`. `zoom` multiplies
#' the extent of the view: `zoom = 0.5` magnifies twice, 1 is no zoom.
#' `fov = 0` is an orthographic projection enclosing the same sphere. An
#' empty scene shows the unit sphere around the origin; a scene of one point
#' a small sphere around it.
#'
#' @param theta Azimuth in degrees, any value.
#' @param phi Elevation in degrees, clamped to \[-90, 90\] with a warning.
#' @param fov Field of view in degrees, clamped to \[0, 179\] with a warning.
#' @param zoom Zoom factor, 0 or more (a negative one is taken as 0 with a
#'   warning). rglvtk reads it as classic RGL has since 0.65, and as rgl 1.x's
#'   [view3d()] and `par3d("zoom")` do: a factor on the extent of the view.
#'   The thesis (and RGL 0.64) read a zoom in \[0, 1\] as a magnification of
#'   `1 + 9 * zoom`; its default 0, kept here, means no zoom and is taken as 1.
#'   So `rgl.viewpoint(theta = 15, phi = 20, zoom = 0.7)` shows the whole
#'   scene a little magnified, as in RGL and rgl.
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
  zoom <- clamp_with_warning(check_number(zoom, "zoom"), "zoom", 0, Inf)
  if (zoom == 0) zoom <- 1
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
#' new device has one, with the default arguments: a headlight, shining from
#' the viewer whichever way the view turns. Lighting is two-sided and there
#' is no global ambient light.
#'
#' Lit shapes follow OpenGL's fixed-function lighting model, which RGL used:
#' directional lights and an infinite viewer (Blinn's half vector between the
#' light and the view direction), so a flat face has one colour, without a
#' hot spot.
#'
#' Given `x`, `y` and `z` (rgl's classic API since 0.93), the light is a point
#' light at that position instead, and `theta` and `phi` are ignored (with a
#' warning when given): it shines from there in every direction, so a flat
#' face is brighter where it is nearer the light and faces the light more
#' squarely. As OpenGL's default light, it has no attenuation. The position is
#' in data coordinates with `viewpoint.rel = FALSE` (the light stays with the
#' data as the view turns), and in eye coordinates with `viewpoint.rel =
#' TRUE`: the viewer at the origin looking down the negative z axis, x to the
#' right and y up (so `(0, 0, 0)` is a lamp at the eye). Lighting is computed
#' per pixel, as for directional lights, with the infinite viewer's
#' highlight.
#'
#' @section Classic RGL:
#' The thesis prints `viewpoint.rel = FALSE`; RGL as shipped defaults to
#' `TRUE` (since 2004), and its C++ default light was viewpoint-relative from
#' the first revision. rglvtk follows RGL as shipped: a light fixed in the
#' scene at `theta = phi = 0` leaves faces that point up or sideways black
#' once the view turns.
#'
#' @param theta,phi Direction towards the light, in degrees; `phi` outside
#'   \[-90, 90\] is clamped with a warning.
#' @param viewpoint.rel `TRUE` (the default): the light moves with the viewer
#'   (the direction is relative to the camera); `FALSE`: it is fixed in the
#'   scene.
#' @param ambient,diffuse,specular Single colours of the light's components,
#'   multiplying the material's.
#' @param x,y,z `NULL` (a directional light), or the position of a point
#'   light: three numbers, or all three coordinates in `x` (a one-row matrix,
#'   list or data frame, as [grDevices::xyz.coords()] takes them).
#' @return The id of the new light, invisibly.
#' @seealso [rgl.pop()] with `type = "lights"`, [light3d()]
#' @examples
#' rgl.open(width = 128, height = 128, offscreen = TRUE)
#' rgl.clear("lights")
#' rgl.light(theta = 45, phi = 30, diffuse = "orange")
#' rgl.light(x = 0, y = 0, z = 2, viewpoint.rel = FALSE, diffuse = "grey60")
#' rgl.ids("lights")
#' rgl.close()
#' @export
rgl.light <- function(theta = 0, phi = 0, viewpoint.rel = TRUE, ambient = "#FFFFFF",
                      diffuse = "#FFFFFF", specular = "#FFFFFF", x = NULL, y = NULL, z = NULL) {
  position <- check_light_position(x, y, z)
  if (!is.null(position) && (!missing(theta) || !missing(phi))) {
    warning("'theta' and 'phi' ignored when 'x' is present", call. = FALSE)
  }
  light_add(theta, phi, viewpoint.rel, ambient, diffuse, specular, position, ensure_device)
}

# Checks and adds a light; `position` NULL (directional, from theta and phi)
# or a point light's x, y, z; `open` opens the device a call needs.
light_add <- function(theta, phi, viewpoint.rel, ambient, diffuse, specular, position, open) {
  if (is.null(position)) {
    theta <- check_number(theta, "theta")
    phi <- clamp_with_warning(check_number(phi, "phi"), "phi", -90, 90)
    position <- numeric(0)
  } else {
    # rgl keeps no direction for a point light.
    theta <- 0
    phi <- 0
  }
  viewpoint.rel <- check_flag(viewpoint.rel, "viewpoint.rel")
  ambient <- check_colors(ambient, "ambient", single = TRUE)[, 1]
  diffuse <- check_colors(diffuse, "diffuse", single = TRUE)[, 1]
  specular <- check_colors(specular, "specular", single = TRUE)[, 1]
  open()
  invisible(vtk_call(rglvtk_light_add, theta, phi, viewpoint.rel, ambient, diffuse, specular,
                     position))
}

#' Set the background and fog
#'
#' `color[1]` clears the window and is the colour of the fog. With
#' `sphere = TRUE` an environment sphere, seen from inside, surrounds the
#' scene in `color[2]` (textured with spherical mapping when a `texture` is
#' given): it turns with the viewpoint but never moves with it. `back` says
#' how its inside is drawn (the default, `"lines"`, a wire frame).
#'
#' Fog (`"linear"`, `"exp"`, `"exp2"`) mixes the fog colour into every shape
#' whose material has `fog = TRUE` by the eye distance `z` of each fragment:
#' the colour is `f * c + (1 - f) * fog` with linear `f = (far - z) / (far -
#' near)` over the camera's near and far planes (the data sphere), exp `f =
#' exp(-rho * z)` and exp2 `f = exp(-(rho * z)^2)`. The density is `rho = 1 /
#' far`: the far side of the data sphere keeps `exp(-1)` (37\\%) of its colour,
#' the near side more, whatever the scale of the data. Text labels are not
#' fogged.
#'
#' @param sphere Whether to draw the environment sphere.
#' @param fogtype `"none"`, `"linear"`, `"exp"` or `"exp2"`.
#' @param color Background colour, then the sphere's colour (recycled).
#' @param back Face style of the sphere's inside, as in [rgl.material()].
#' @param ... Further material arguments for the sphere (`texture`, `lit`, ...).
#' @return The id of the new background, invisibly.
#' @examples
#' rgl.open(width = 160, height = 120, offscreen = TRUE)
#' rgl.bg(color = c("grey20", "steelblue"), sphere = TRUE, fogtype = "linear")
#' rgl.spheres(rnorm(30), rnorm(30), rnorm(30), radius = 0.2, color = "orange")
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.bg <- function(sphere = FALSE, fogtype = "none", color = c("black", "white"),
                   back = "lines", ...) {
  sphere <- check_flag(sphere, "sphere")
  fogtype <- check_choice(fogtype, "fogtype", c("none", "linear", "exp", "exp2"))
  material <- material_from_dots(color = color, back = back, ...)
  ensure_device()
  invisible(vtk_call(rglvtk_bg_set, sphere, fogtype, material$color, material$alpha, material))
}

#' Set the bounding-box decoration
#'
#' Draws the box around all shapes (it follows them as they come and go) with
#' only the inside of its far faces, in `color[1]`, and for each axis tick
#' marks and labels, in `color[2]`, on the contour edge of the drawn faces
#' nearest the viewer -- chosen again whenever the view turns (thesis section
#' 5.5.2). `rgl.pop("bbox")` removes it.
#'
#' Per axis, ticks are at the values `at` (labelled `lab`, or the values), or
#' at the multiples of `unit` > 0, or `len` ticks evenly over the extent;
#' values outside the box, `NA` and duplicates are dropped, and a unit that
#' would make more than 100 ticks falls back to `len` with a warning. `at`
#' holds at most 1000 values per axis (more is an error naming `xat`, `yat`
#' or `zat`). Tick
#' length: the radius of the box's bounding sphere divided by `marklen` when
#' `marklen.rel`, else `marklen` in data units. The view frames the box with
#' room for its ticks and labels.
#'
#' @param xat,yat,zat Tick values (at most 1000 per axis), or `NULL`.
#' @param xlab,ylab,zlab Labels for `at`, or `NULL` for the values.
#' @param xunit,yunit,zunit Tick spacing; 0 for none.
#' @param xlen,ylen,zlen Number of evenly spaced ticks (0 to 100).
#' @param marklen,marklen.rel Tick length, see Details.
#' @param ... Material arguments: `color` (box, ticks), `alpha`, `lit`, ...
#' @return The id of the new decoration, invisibly.
#' @examples
#' rgl.open(width = 200, height = 200, offscreen = TRUE)
#' rgl.spheres(rnorm(30), rnorm(30), rnorm(30), radius = 0.1, color = "orange")
#' rgl.bbox(color = c("#333377", "white"), xunit = 0.5)
#' rgl.scene()$bbox$edges
#' rgl.snapshot(tempfile(fileext = ".png"))
#' rgl.close()
#' @export
rgl.bbox <- function(xat = NULL, xlab = NULL, xunit = 0, xlen = 5,
                     yat = NULL, ylab = NULL, yunit = 0, ylen = 5,
                     zat = NULL, zlab = NULL, zunit = 0, zlen = 5,
                     marklen = 15, marklen.rel = TRUE, ...) {
  axes <- list(bbox_axis(xat, xlab, xunit, xlen, "x"), bbox_axis(yat, ylab, yunit, ylen, "y"),
               bbox_axis(zat, zlab, zunit, zlen, "z"))
  marklen <- check_number(marklen, "marklen")
  if (marklen <= 0) stop_arg("marklen", "must be greater than 0")
  marklen.rel <- check_flag(marklen.rel, "marklen.rel")
  material <- material_from_dots(...)
  ensure_device()
  invisible(vtk_call(rglvtk_bbox_set, axes[[1]], axes[[2]], axes[[3]], marklen, marklen.rel,
                     material$color, material$alpha, material, font_file(), text_size()))
}

# Tick values per axis: each is drawn and labelled (as rgl.texts() would),
# so far more than fit on an axis only cost time.
max_tick_values <- 1000L

bbox_axis <- function(at, lab, unit, len, axis) {
  name <- function(what) paste0(axis, what)
  if (!is.null(at) && (!is.numeric(at) || length(at) == 0L)) {
    stop_arg(name("at"), "must be numeric tick values or NULL")
  }
  if (length(at) > max_tick_values) {
    stop_arg(name("at"), sprintf("must have at most %d tick values, not %d", max_tick_values,
                                 length(at)))
  }
  if (!is.null(lab)) {
    if (is.null(at)) stop_arg(name("lab"), sprintf("needs '%s'", name("at")))
    if (!is.atomic(lab) || length(lab) != length(at)) {
      stop_arg(name("lab"), sprintf("must have one label per value of '%s'", name("at")))
    }
    lab <- check_labels(lab, name("lab"))
  }
  unit <- check_number(unit, name("unit"))
  if (unit < 0) stop_arg(name("unit"), "must be >= 0")
  len <- check_count(len, name("len"), min = 0, max = 100)
  list(at = if (is.null(at)) numeric() else as.double(at),
       lab = if (is.null(lab)) character() else lab,
       unit = unit, len = len)
}
