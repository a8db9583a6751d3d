#' Parameters of a device, the rgl 1.x way
#'
#' `par3d()` reads and sets the parameters of the current device and
#' subscene as rgl 1.x's `par3d()` does: `par3d("userMatrix")` is one value,
#' `par3d("FOV", "zoom")` a list, `par3d()` the list of all of them
#' (`no.readonly = TRUE`: those that can be set, so that `old <- par3d(no.readonly
#' = TRUE); ...; par3d(old)` restores them), and `par3d(userMatrix = m, FOV =
#' 0)` sets them and returns their previous values invisibly. A list as the
#' only argument works as named arguments. Every value is checked before
#' anything changes: a bad one is an error naming it.
#'
#' @section The camera:
#' rgl's camera looks at the centre of the scene's bounding box from the
#' positive z axis of the *rotated* scene: the data is scaled by `scale` and
#' turned by `userMatrix` about that centre, from a distance at which a field
#' of view of `FOV` degrees encloses the bounding sphere (of the scaled box);
#' `zoom` multiplies the extent of the view (smaller is bigger, 1 is the
#' default). rglvtk's viewpoint ([rgl.viewpoint()]) is an orbit (theta, phi)
#' around the same centre followed by the same user matrix and scale, so
#' with the orbit at theta = phi = 0 (where [open3d()], [view3d()] and
#' `par3d(userMatrix = )` put it) the two cameras are the same. The mouse and
#' [rgl.viewpoint()] move the orbit; `par3d("userMatrix")` then reports the
#' orbit's rotation times the user matrix, which is what rgl's user matrix
#' would be for that picture. The zoom is one factor, the same for
#' `par3d("zoom")`, [view3d()], [rgl.viewpoint()], the mouse and
#' `rgl.scene()$viewpoint$zoom` (SPEC 4). `FOV = 0` is an orthographic
#' projection.
#'
#' @section Parameters:
#' * `userMatrix` (4 x 4), `scale` (3 positive numbers), `zoom` (> 0), `FOV`
#'   (0 to 179): the camera, see above. A camera the GL cannot draw with is
#'   an error naming the argument, and the view stays as it was: matrices or
#'   a transformed data box beyond single precision, a singular user matrix
#'   or scale, a box sent to infinity, near and far planes too close for the
#'   depth buffer (a `FOV` below about 0.001 degrees; 0 is orthographic), or a
#'   magnification floats cannot place (`zoom` below about 3e-5). The same
#'   holds for [view3d()], [observer3d()], [aspect3d()] and [rgl.viewpoint()].
#' * `userProjection` (4 x 4, the identity at first): a change of the
#'   projection, as rgl's. rgl applies it in its row-vector convention (the
#'   one of its `translationMatrix()` and `scaleMatrix()`, with the shift in
#'   the last row), so `projMatrix` is `t(userProjection) %*%` the frustum's
#'   matrix; rglvtk does the same, and draws it so.
#' * `viewport`: the current subscene's viewport in pixels, `c(x, y, width,
#'   height)` from the bottom-left corner.
#' * `windowRect`: `c(left, top, right, bottom)` of the window. Setting it
#'   resizes the window, shown or offscreen, and draws it again; the
#'   subscenes' viewports are fractions of the window (or of their parent's
#'   viewport) and follow, so `par3d("viewport")` reports the new pixels. A
#'   shown window is also moved to the left and top given (a window manager
#'   may put it elsewhere: `par3d("windowRect")` reports the position last
#'   set, not where the window manager put it). A size larger than
#'   the GL renders (its largest frame side, 8192 at most) or than the memory
#'   can hold (about 32 bytes a pixel) is an error naming `windowRect`, and the
#'   window keeps its size.
#' * `listeners`: the subscenes a mouse drag in this one moves too (by
#'   default just this one), as [mfrow3d()]'s `sharedMouse` sets them.
#' * `mouseMode`: what the mouse does in the current subscene, as in rgl:
#'   `c(none, left, right, middle, wheel)`, set whole or partly by name
#'   (`par3d(mouseMode = c(left = "zoom"))`); see [mouseMode].
#' * `skipRedraw`: while `TRUE`, a shown window is not drawn again as the
#'   scene changes (snapshots and [rgl.pixels()] still render); setting it
#'   back to `FALSE` draws it. For the whole device.
#' * `ignoreExtent`: while `TRUE`, the shapes added do not count in the
#'   bounding box (`par3d("bbox")`) that the camera frames, as in rgl; the
#'   flag stays with each shape (also when it is added to another subscene).
#'   For the whole device.
#' * `cex`, `family`, `font`, `useFreeType`: the defaults of [text3d()];
#'   `family` `"sans"`, `"serif"` or `"mono"` and `font` 1 (plain) to 4 (bold
#'   italic) pick a DejaVu font, `cex` scales its 16-pixel size.
#' * Read-only (setting one is a warning, as in rgl, and the other values
#'   are set): `bbox` (the data's `c(xmin, xmax, ymin, ymax, zmin, zmax)`:
#'   the subscene's shapes and its children's that count in its extent,
#'   without the shapes added under `ignoreExtent`; `Inf`s when empty),
#'   `modelMatrix` and `projMatrix` (as [rgl.projection()]: rgl's matrices
#'   for the same scene), `observer` (the camera in the rotated scene's
#'   coordinates: `c(0, 0, distance)` unless [observer3d()] moved it),
#'   `antialias` (samples, 0 without multisampling), `fontname`,
#'   `maxClipPlanes` (6), `glVersion` (`NA`) and `activeSubscene`.
#'
#' @param ... Names of parameters to read, or named values to set.
#' @param no.readonly With no other arguments: leave out the read-only ones.
#' @param dev,subscene The device and subscene to act on.
#' @return See Description.
#' @seealso [view3d()], [open3d()], [rgl.scene()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(rnorm(10), rnorm(10), rnorm(10), radius = 0.2, color = "orange")
#' par3d("FOV")
#' round(par3d("userMatrix"), 3)       # r3dDefaults$userMatrix
#' old <- par3d(zoom = 0.5, FOV = 45)  # magnify twice
#' str(old)
#' par3d(old)
#' names(par3d(no.readonly = TRUE))
#' close3d()
#' @export
par3d <- function(..., no.readonly = FALSE, dev = cur3d(), subscene = currentSubscene3d(dev)) {
  args <- list(...)
  check_flag(no.readonly, "no.readonly")
  single <- FALSE
  if (!length(args)) {
    args <- as.list(if (no.readonly) setdiff(par3d_names, par3d_readonly) else par3d_names)
  } else {
    if (is.null(names(args)) && all(vapply(args, is.character, logical(1)))) {
      args <- as.list(unlist(args))
    }
    if (length(args) == 1L) {
      if (is.list(args[[1]]) || is.null(args[[1]])) {
        args <- as.list(args[[1]])
      } else if (is.null(names(args))) {
        single <- TRUE
      }
    }
  }
  if (rglvtk_device_cur() == 0L) open3d()
  if (missing(dev)) dev <- cur3d()
  dev <- check_count(dev, "dev")
  previous_dev <- cur3d()
  if (dev != previous_dev) {
    set3d(dev, silent = TRUE)
    on.exit(set3d(previous_dev, silent = TRUE), add = TRUE)
  }
  current <- currentSubscene3d()
  subscene <- if (missing(subscene)) current else existing_subscene(subscene, "subscene")
  if (subscene != current) {
    useSubscene3d(subscene)
    on.exit(useSubscene3d(current), add = TRUE)
  }
  if (is.null(names(args))) {
    wanted <- unlist(args, use.names = FALSE)
    values <- read_par3d(wanted)
    return(if (single) values[[1]] else values)
  }
  if (any(!nzchar(names(args)))) {
    stop("par3d() takes names to read or named values to set, not both", call. = FALSE)
  }
  changes <- check_par3d_args(args)
  old <- read_par3d(setdiff(names(changes), ".window"))
  apply_par3d(changes)
  invisible(old)
}

par3d_names <- c("antialias", "FOV", "ignoreExtent", "listeners", "mouseMode", "observer",
                 "modelMatrix", "projMatrix", "skipRedraw", "userMatrix", "userProjection",
                 "scale", "viewport", "zoom", "bbox", "windowRect", "family", "font", "cex",
                 "useFreeType", "fontname", "maxClipPlanes", "glVersion", "activeSubscene")
par3d_readonly <- c("antialias", "observer", "modelMatrix", "projMatrix", "bbox", "fontname",
                    "maxClipPlanes", "glVersion", "activeSubscene")
mouse_modes <- c("none", "trackball", "xAxis", "yAxis", "zAxis", "polar", "selecting", "zoom",
                 "fov", "user", "pull", "push")

# The values of the parameters `names` of the current device and subscene.
read_par3d <- function(names) {
  bad <- setdiff(names, par3d_names)
  if (length(bad)) {
    stop_arg(bad[1], sprintf("is not a par3d() parameter; they are %s",
                             paste(par3d_names, collapse = ", ")))
  }
  s <- vtk_call(rglvtk_scene)
  state <- device_state()
  vp <- s$viewpoint
  projection <- if (any(names %in% c("modelMatrix", "projMatrix"))) vtk_call(rglvtk_projection)
  one <- function(name) switch(name,
    antialias = {
      q <- vtk_call(rglvtk_quality_get)
      if (identical(q$antialias, "msaa")) 4L else 0L
    },
    FOV = vp$fov,
    ignoreExtent = vtk_call(rglvtk_device_flags, NA, NA)$ignoreExtent,
    listeners = {
      l <- vtk_call(rglvtk_subscene_info, s$subscene)$listeners
      if (length(l)) l else s$subscene
    },
    mouseMode = mouse_mode_read(),
    observer = s$camera$observer,
    modelMatrix = projection$model,
    projMatrix = projection$proj,
    skipRedraw = vtk_call(rglvtk_device_flags, NA, NA)$skipRedraw,
    userMatrix = orbit_matrix(vp$theta, vp$phi) %*% vp$userMatrix,
    userProjection = vp$userProjection,
    scale = vp$scale,
    viewport = {
      px <- vtk_call(rglvtk_subscene_info, s$subscene)$pixels
      stats::setNames(as.integer(px), c("x", "y", "width", "height"))
    },
    zoom = vp$zoom,
    # As rgl: the subscene's shapes and those of the children that count in
    # its extent, without the shapes added under ignoreExtent.
    bbox = vtk_call(rglvtk_subscene_info, s$subscene)$extent,
    windowRect = {
      origin <- par3d_window_origin()
      as.integer(c(origin, origin + c(s$device$width, s$device$height)))
    },
    family = state$family,
    font = state$font,
    cex = state$cex,
    useFreeType = state$useFreeType,
    fontname = font_file_for(state$family[1], state$font[1]),
    maxClipPlanes = 6L,
    glVersion = NA_real_,
    activeSubscene = s$subscene)
  stats::setNames(lapply(names, one), names)
}

# The left and top of the current device's window as par3d() last set them.
par3d_window_origin <- function() {
  origin <- device_state()$windowOrigin
  if (is.null(origin)) c(0L, 0L) else origin
}

# Checks the named values of a par3d() call, before anything changes.
# Returns them under their full names, normalised.
check_par3d_args <- function(args) {
  if (!length(args)) return(list())
  given <- names(args)
  if (is.null(given) || any(!nzchar(given))) stop("par3d() values must be named", call. = FALSE)
  bad <- setdiff(given, par3d_names)
  if (length(bad)) {
    stop_arg(bad[1], sprintf("is not a par3d() parameter; they are %s",
                             paste(par3d_names, collapse = ", ")))
  }
  # As rgl: a read-only parameter is a warning, and the others are set.
  for (name in intersect(given, par3d_readonly)) {
    warning(sprintf('parameter "%s" cannot be set', name), call. = FALSE)
  }
  out <- list()
  for (name in setdiff(given, par3d_readonly)) {
    value <- args[[name]]
    out[[name]] <- switch(name,
      userMatrix = check_user_matrix(value, "userMatrix"),
      userProjection = check_user_matrix(value, "userProjection"),
      scale = {
        if (!is.numeric(value) || length(value) != 3L || any(!is.finite(value)) || any(value <= 0)) {
          stop_arg("scale", "must be 3 finite numbers > 0")
        }
        as.double(value)
      },
      zoom = {
        value <- check_number(value, "zoom")
        if (value <= 0) stop_arg("zoom", "must be greater than 0")
        value
      },
      FOV = clamp_with_warning(check_number(value, "FOV"), "FOV", 0, 179),
      viewport = check_pixel_viewport(value, "viewport"),
      listeners = {
        if (!is.numeric(value) || !length(value)) stop_arg("listeners", "must be subscene ids")
        vapply(value, existing_subscene, integer(1), name = "listeners")
      },
      windowRect = {
        window_size(value, "windowRect")
        as.integer(round(if (length(value) == 2L) c(0, 0, value) else value))
      },
      mouseMode = check_mouse_mode(value),
      skipRedraw = check_flag(value, "skipRedraw"),
      ignoreExtent = check_flag(value, "ignoreExtent"),
      useFreeType = check_flag(value, "useFreeType"),
      cex = {
        if (!is.numeric(value) || !length(value) || any(!is.finite(value)) || any(value <= 0)) {
          stop_arg("cex", "must be numbers > 0")
        }
        as.double(value)
      },
      family = {
        if (!is.character(value) || !length(value) || anyNA(value)) {
          stop_arg("family", "must be font family names such as \"sans\", \"serif\", \"mono\"")
        }
        value
      },
      font = check_fonts(value))
  }
  out
}

check_fonts <- function(value, name = "font") {
  if (!is.numeric(value) || !length(value) || anyNA(value) || any(value != round(value)) ||
      any(value < 1 | value > 5)) {
    stop_arg(name, "must be whole numbers from 1 to 5 (plain, bold, italic, bold italic, symbol)")
  }
  as.integer(value)
}

check_user_matrix <- function(value, name) {
  if (!is.numeric(value) || !is.matrix(value) || !all(dim(value) == 4L) || any(!is.finite(value))) {
    stop_arg(name, "must be a 4 x 4 matrix of finite numbers")
  }
  m <- unname(value)
  storage.mode(m) <- "double"
  m
}

check_mouse_mode <- function(value) {
  if (!is.character(value) || !length(value) || length(value) > 5L || anyNA(value)) {
    stop_arg("mouseMode", "must be up to 5 mouse modes (none, left, right, middle, wheel)")
  }
  bad <- setdiff(value, mouse_modes)
  if (length(bad)) {
    stop_arg("mouseMode", sprintf("has an unknown mode \"%s\"; modes are %s", bad[1],
                                  paste(mouse_modes, collapse = ", ")))
  }
  buttons <- c("none", "left", "right", "middle", "wheel")
  if (!is.null(names(value))) {
    unknown <- setdiff(names(value), buttons)
    if (length(unknown)) stop_arg("mouseMode", sprintf("has an unknown button \"%s\"", unknown[1]))
    return(value)
  }
  if (length(value) < 5L) value <- c("none", value)
  value
}

# Applies checked par3d() changes to the current device and subscene.
apply_par3d <- function(changes, argument = NULL) {
  if (!length(changes)) return(invisible())
  # First: the one change the GL or the memory can refuse, before any other.
  if (!is.null(changes$windowRect)) {
    rect <- changes$windowRect
    size <- rect[3:4] - rect[1:2]
    sub <- currentSubscene3d()
    info <- vtk_call(rglvtk_subscene_info, sub)
    window <- vtk_call(rglvtk_scene)$device
    # The subscenes' viewports are fractions of the window (or of their
    # parent's): they follow the new size. As rgl, the current subscene's
    # is then set to its old pixels scaled and rounded.
    vtk_call(rglvtk_device_resize, size[1], size[2], "windowRect")
    if (any(rect[1:2] != par3d_window_origin())) vtk_call(rglvtk_device_move, rect[1], rect[2])
    set_device_state(windowOrigin = as.integer(rect[1:2]))
    if (is.null(changes$viewport) && info$parent != 0L) {
      scaled <- round(info$pixels * rep(size / c(window$width, window$height), 2))
      vtk_call(rglvtk_subscene_set_viewport, sub, pmax(scaled, c(-Inf, -Inf, 1, 1)))
    }
  }
  camera <- list()
  if (!is.null(changes$userMatrix)) {
    camera$theta <- 0
    camera$phi <- 0
    camera$userMatrix <- changes$userMatrix
  }
  if (!is.null(changes$userProjection)) camera$userProjection <- changes$userProjection
  if (!is.null(changes$scale)) camera$scale <- changes$scale
  if (!is.null(changes$FOV)) camera$fov <- changes$FOV
  if (!is.null(changes$zoom)) camera$zoom <- changes$zoom
  if (length(camera)) {
    # A camera the GL cannot draw with is refused (src/model/CameraLimits.h),
    # naming the arguments that changed it.
    given <- intersect(c("userMatrix", "userProjection", "scale", "FOV", "zoom"), names(changes))
    camera$argument <- if (is.null(argument)) quoted_names(given) else argument
    vtk_call(rglvtk_viewpoint_modify, camera, FALSE)
  }
  if (!is.null(changes$viewport)) {
    vtk_call(rglvtk_subscene_set_viewport, currentSubscene3d(), changes$viewport)
  }
  if (!is.null(changes$listeners)) {
    vtk_call(rglvtk_subscene_set_listeners, currentSubscene3d(), changes$listeners)
  }
  if (!is.null(changes$ignoreExtent) || !is.null(changes$skipRedraw)) {
    vtk_call(rglvtk_device_flags,
             if (is.null(changes$skipRedraw)) NA else changes$skipRedraw,
             if (is.null(changes$ignoreExtent)) NA else changes$ignoreExtent)
  }
  if (!is.null(changes$mouseMode)) mouse_mode_apply(changes$mouseMode)
  for (name in c("useFreeType", "cex", "family", "font")) {
    if (!is.null(changes[[name]])) do.call(set_device_state, stats::setNames(list(changes[[name]]), name))
  }
  invisible()
}

# "'a'" or "'a', 'b'": argument names as messages quote them.
quoted_names <- function(names) paste0("'", names, "'", collapse = ", ")

# rgl's rotation of a view from (theta, phi): rot(phi, x) %*% rot(-theta, y).
orbit_matrix <- function(theta, phi) {
  rotation_matrix(phi * pi / 180, 1, 0, 0) %*% rotation_matrix(-theta * pi / 180, 0, 1, 0)
}

# A 4 x 4 rotation by `angle` (radians, counter-clockwise looking down the
# axis towards the origin) about the axis (x, y, z).
rotation_matrix <- function(angle, x, y, z) {
  u <- c(x, y, z) / sqrt(x^2 + y^2 + z^2)
  cs <- cos(angle)
  sn <- sin(angle)
  r <- cs * diag(3) + sn * rbind(c(0, -u[3], u[2]), c(u[3], 0, -u[1]), c(-u[2], u[1], 0)) +
    (1 - cs) * outer(u, u)
  out <- diag(4)
  out[1:3, 1:3] <- r
  out
}

#' Set the viewpoint, the rgl 1.x way
#'
#' rgl 1.x's `view3d()`: the scene seen from azimuth `theta` and elevation
#' `phi` (degrees), which rgl (and rglvtk) turn into the user matrix
#' `rot(phi, x) %*% rot(-theta, y)`; or, given `userMatrix`, that matrix. As in
#' rgl, the defaults are those of a new call, not the current values: the
#' field of view becomes 60 and the zoom 1 unless given. `type` says which
#' half is set: `"userviewpoint"` (field of view and zoom) and/or
#' `"modelviewpoint"` (user matrix and scale). See [par3d()] for how this
#' camera is rglvtk's viewpoint.
#'
#' @param theta,phi Azimuth and elevation in degrees; `phi` is clamped to
#'   \[-90, 90\] with a warning.
#' @param fov Field of view in degrees, 0 (orthographic) to 179.
#' @param zoom rgl's zoom, > 0: the extent of the view is multiplied by it.
#' @param scale Scale of the x, y and z axes; by default the current one.
#' @param interactive Whether the mouse may move the view.
#' @param userMatrix A 4 x 4 matrix used instead of `theta` and `phi`.
#' @param type `"userviewpoint"`, `"modelviewpoint"` or both.
#' @return The id of the new viewpoint, invisibly.
#' @seealso [par3d()], [rgl.viewpoint()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0, color = "steelblue")
#' view3d(theta = 30, phi = 20)
#' round(par3d("userMatrix"), 3)
#' view3d(userMatrix = diag(4), fov = 0, zoom = 0.8)  # straight down z, orthographic
#' par3d("zoom")
#' close3d()
#' @export
view3d <- function(theta = 0, phi = 15, fov = 60, zoom = 1, scale = par3d("scale"),
                   interactive = TRUE, userMatrix, type = c("userviewpoint", "modelviewpoint")) {
  theta <- check_number(theta, "theta")
  phi <- clamp_with_warning(check_number(phi, "phi"), "phi", -90, 90)
  fov <- clamp_with_warning(check_number(fov, "fov"), "fov", 0, 179)
  zoom <- check_number(zoom, "zoom")
  if (zoom <= 0) stop_arg("zoom", "must be greater than 0")
  interactive <- check_flag(interactive, "interactive")
  if (!is.character(type) || !length(type) || anyNA(type)) {
    stop_arg("type", 'must be "userviewpoint" and/or "modelviewpoint"')
  }
  type <- vapply(type, check_choice, character(1), name = "type",
                 choices = c("userviewpoint", "modelviewpoint"))
  matrix <- if (missing(userMatrix)) orbit_matrix(theta, phi) else
    check_user_matrix(userMatrix, "userMatrix")
  ensure_device3d()
  if (!missing(scale)) {
    if (!is.numeric(scale) || length(scale) != 3L || any(!is.finite(scale)) || any(scale <= 0)) {
      stop_arg("scale", "must be 3 finite numbers > 0")
    }
  }
  given <- intersect(c("theta", "phi", "fov", "zoom", "scale", "userMatrix"),
                     names(match.call())[-1])
  changes <- list(interactive = interactive,
                  argument = if (length(given)) quoted_names(given) else "view3d()")
  if ("userviewpoint" %in% type) {
    changes$fov <- fov
    changes$zoom <- zoom
  }
  if ("modelviewpoint" %in% type) {
    changes$theta <- 0
    changes$phi <- 0
    changes$userMatrix <- matrix
    changes$scale <- as.double(scale)
  }
  invisible(vtk_call(rglvtk_viewpoint_modify, changes, TRUE))
}

#' Set the background, the rgl 1.x way
#'
#' rgl 1.x's `bg3d()`: the background colour (by default
#' `getr3dDefaults("bg", "color")`, white), optionally an environment sphere
#' and fog, as [rgl.bg()] draws them. The sphere is drawn with the
#' persistent material ([material3d()]) and the material arguments of `...`,
#' unlit unless `lit = TRUE` is given. A `sphere` or `fogtype` not given
#' keeps the current background's.
#'
#' @param color Background colour, and the sphere's (recycled).
#' @param sphere Whether to draw the environment sphere.
#' @param back How the sphere's inside is drawn, see [material3d()].
#' @param fogtype `"none"`, `"linear"`, `"exp"` or `"exp2"`.
#' @param fogScale rgl's fog density factor: must be a number > 0; rglvtk's
#'   density is fixed (see [rgl.bg()]), so it has no effect.
#' @param col rgl's alias of `color`.
#' @param ... Further material arguments.
#' @return The id of the new background, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 160, 160))
#' spheres3d(0, 0, 0, radius = 1, color = "orange")
#' bg3d("lightblue")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
bg3d <- function(color, sphere = FALSE, back = "lines", fogtype = "none", fogScale = 1, col,
                 ...) {
  if (missing(color)) {
    color <- if (!missing(col)) col else getr3dDefaults("bg", "color")
    if (is.null(color)) color <- "white"
  }
  fogScale <- check_number(fogScale, "fogScale")
  if (fogScale <= 0) stop_arg("fogScale", "must be greater than 0")
  ensure_device3d()
  if (missing(sphere) || missing(fogtype)) {
    current <- vtk_call(rglvtk_scene)$background
    if (missing(sphere)) sphere <- isTRUE(current$sphere)
    if (missing(fogtype)) fogtype <- current$fog
  }
  sphere <- check_flag(sphere, "sphere")
  fogtype <- check_choice(fogtype, "fogtype", c("none", "linear", "exp", "exp2"))
  dots <- list(...)
  if (is.null(dots$lit)) dots$lit <- FALSE
  material <- do.call(material3d_call, c(list(color = color, back = back), dots))
  invisible(vtk_call(rglvtk_bg_set, sphere, fogtype, material$color, material$alpha, material))
}

#' Add a light, the rgl 1.x way
#'
#' rgl 1.x's `light3d()`: a directional light from azimuth `theta` and
#' elevation `phi`, as [rgl.light()] adds it (the *3d default `phi` is 15
#' degrees), or, given `x`, `y` and `z`, a point light at that position
#' (`theta` and `phi` are then ignored, with a warning when given). A new
#' device has one light (theta 0, phi 0, relative to the viewer), in rgl and
#' in rglvtk; a scene holds at most 8.
#'
#' A point light shines from its position in every direction, without
#' attenuation (OpenGL's default, as in rgl). With `viewpoint.rel = FALSE` the
#' position is in data coordinates and the light stays with the data as the
#' view turns; with `viewpoint.rel = TRUE` (the default) it is relative to
#' the viewer: in eye coordinates, the eye at the origin looking down the
#' negative z axis, x to the right and y up. rglvtk lights per pixel with an
#' infinite viewer (see [rgl.light()]); rgl 1.0.1 lights per vertex, so on
#' coarse meshes its point-light gradients are coarser. The widget
#' ([rglwidget()]) lights point lights too.
#'
#' @inheritParams rgl.light
#' @param x,y,z `NULL` (a directional light), or the position of a point
#'   light: three numbers, or all three coordinates in `x` (a one-row matrix,
#'   list or data frame, as [grDevices::xyz.coords()] takes them).
#' @return The id of the new light, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 160, 160))
#' clear3d("lights")
#' light3d(theta = -45, phi = 30, diffuse = "gold")
#' spheres3d(0, 0, 0, radius = 1, color = "white")
#' snapshot3d(tempfile(fileext = ".png"))
#' # A lamp just above a floor, fixed in the scene: the floor is brightest
#' # under it.
#' clear3d()
#' quads3d(c(-2, 2, 2, -2), c(-2, -2, 2, 2), 0, color = "white", specular = "black")
#' light3d(x = 0.5, y = 0.5, z = 0.7, viewpoint.rel = FALSE)
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
light3d <- function(theta = 0, phi = 15, x = NULL, y = NULL, z = NULL, viewpoint.rel = TRUE,
                    ambient = "#FFFFFF", diffuse = "#FFFFFF", specular = "#FFFFFF") {
  position <- check_light_position(x, y, z)
  if (!is.null(position) && (!missing(theta) || !missing(phi))) {
    warning("'theta' and 'phi' ignored when 'x' is present", call. = FALSE)
  }
  light_add(theta, phi, viewpoint.rel, ambient, diffuse, specular, position, ensure_device3d)
}

#' Place the observer, the rgl 1.x way
#'
#' rgl 1.x's `observer3d()`: puts the camera at `(x, y, z)` in the
#' coordinates of the rotated scene (the data after [par3d()]'s
#' `modelMatrix` without its last translation: the origin at the centre of
#' the bounding box, z pointing at the viewer), looking down the negative
#' z axis. As in rgl, the near and far planes move with it, the field of view
#' keeps its angle, and the view window shifts with the observer's x and
#' y, so that moving the observer sideways moves the picture. With `auto =
#' TRUE` the observer goes back to rgl's automatic place, `c(0, 0, d)` at the
#' distance `d` at which the field of view encloses the scene's bounding
#' sphere (it then follows the scene as it grows); with no coordinates and
#' `auto = FALSE` it stays where it is now and no longer follows.
#' `par3d("observer")` reads it.
#'
#' @param x,y,z The observer's position, in any form
#'   [grDevices::xyz.coords()] accepts: one point.
#' @param auto Whether the observer is placed automatically.
#' @return The previous position, invisibly.
#' @seealso [par3d()], [view3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(0, 0, 0, radius = 1, color = "red")
#' par3d("observer")             # c(0, 0, distance)
#' observer3d(0, 0, 4)           # nearer: the sphere looks bigger
#' observer3d(1, 0, 4)           # moved right: the sphere moves left
#' observer3d(auto = TRUE)
#' par3d("observer")
#' close3d()
#' @export
observer3d <- function(x, y = NULL, z = NULL, auto = FALSE) {
  auto <- check_flag(auto, "auto")
  location <- if (missing(x)) rep(NA_real_, 3) else {
    xyz <- check_coordinates(x, y, z)
    p <- c(xyz$x, xyz$y, xyz$z)
    if (length(p) != 3L) stop_arg("x", "must give a single point for the observer")
    if (any(!is.finite(p))) stop_arg("x", "must give a finite point for the observer")
    as.double(p)
  }
  ensure_device3d()
  previous <- par3d("observer")
  vtk_call(rglvtk_viewpoint_modify,
           list(observer = if (auto) NULL else location, argument = if (auto) "'auto'" else "'x'"),
           FALSE)
  invisible(previous)
}
