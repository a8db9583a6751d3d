#' Open, select, clear and close devices the rgl 1.x way
#'
#' `open3d()` opens a new device, makes it current and sets it up from
#' `params` (by default [r3dDefaults], as rgl 1.x does): a white background,
#' the persistent material ([material3d()]) black, a field of view of 30
#' degrees and rgl's starting user matrix, which turns the z axis up and
#' shows the scene from 20 degrees above the x-y plane. Named arguments in
#' `...` replace entries of `params`: `open3d(FOV = 0)`, `open3d(bg =
#' list(color = "black"))`, `open3d(windowRect = c(0, 0, 400, 300))` (the
#' window's size: rgl's default window is 256 x 256), and rglvtk's own
#' [rgl.open()] arguments `offscreen`, `interactor` and `quality`. The other
#' entries go to [par3d()].
#'
#' `close3d()` closes devices (the current one by default); `cur3d()` is the
#' current device's id (0 when none is open); `set3d()` makes another device
#' current and returns the previous one. These and the `rgl.*` functions
#' share one set of devices.
#'
#' `clear3d()` removes objects of the given types from the scene (with
#' `subscene = 0`, the current subscene's; with a subscene id, from that
#' subscene) and puts `"material"`, `"viewpoint"` and `"background"` back to
#' `defaults`: `"shapes"`, `"lights"`, `"bboxdeco"`, `"background"`,
#' `"material"`, `"viewpoint"` (rgl's `"userviewpoint"`, field of view and
#' zoom, and `"modelviewpoint"`, the user matrix) and `"all"` (partial
#' matching). As in rgl, `clear3d("lights")` leaves no light: add one with
#' [light3d()].
#'
#' @param ... Named entries that replace those of `params`.
#' @param params A list as [r3dDefaults].
#' @param useNULL rgl's null device draws nothing; rglvtk has none, so
#'   `TRUE` opens an offscreen device instead (which draws, and can be
#'   snapshotted).
#' @param silent Whether `open3d()` returns its id invisibly (rglvtk always
#'   does) and `close3d()` keeps quiet.
#' @param dev Device ids.
#' @param type What `clear3d()` removes or resets, see Details.
#' @param defaults What `clear3d()` puts back: a list as [r3dDefaults].
#' @param subscene `0`: the current subscene; otherwise a subscene id.
#' @return `open3d()`: the new device's id, invisibly. `close3d()`: the
#'   current device afterwards (0 if none), invisibly. `cur3d()`: the current
#'   id. `set3d()`: the previously current id. `clear3d()`: `NULL`,
#'   invisibly.
#' @seealso [rgl.open()], [par3d()], [material3d()], [snapshot3d()]
#' @examples
#' a <- open3d(windowRect = c(0, 0, 200, 200))
#' b <- open3d(windowRect = c(0, 0, 200, 200))
#' cur3d() == b
#' set3d(a)
#' points3d(rnorm(10), rnorm(10), rnorm(10))
#' material3d("color")          # black: r3dDefaults
#' clear3d()                     # shapes, bbox, material
#' nrow(ids3d())                 # 0
#' close3d(c(a, b))
#' cur3d()
#' @export
open3d <- function(..., params = getr3dDefaults(), useNULL = FALSE, silent = FALSE) {
  args <- list(...)
  if (length(args) && (is.null(names(args)) || any(!nzchar(names(args))))) {
    stop("open3d() parameters must be named", call. = FALSE)
  }
  if (!is.list(params)) stop_arg("params", "must be a list, as r3dDefaults")
  check_flag(useNULL, "useNULL")
  check_flag(silent, "silent")
  if (!is.null(args$material)) {
    params$material <- utils::modifyList(as.list(params$material), as.list(args$material))
    args$material <- NULL
  }
  params[names(args)] <- args
  params$useNULL <- NULL
  params$silent <- NULL
  # What rgl.open() takes; the window's size from windowRect.
  size <- c(256L, 256L)
  origin <- c(0L, 0L)
  if (!is.null(params$windowRect)) {
    size <- window_size(params$windowRect, "windowRect")
    if (length(params$windowRect) == 4L) origin <- as.integer(round(params$windowRect[1:2]))
    params$windowRect <- NULL
  }
  open_args <- list(width = size[1], height = size[2],
                    offscreen = if (useNULL) TRUE else NA)
  for (name in c("offscreen", "interactor", "quality")) {
    if (!is.null(params[[name]])) open_args[[name]] <- params[[name]]
    params[[name]] <- NULL
  }
  material <- merge_material3d(material3d_defaults(), as.list(params$material))
  bg <- params$bg
  params$material <- NULL
  params$bg <- NULL
  # Checked before anything opens: a bad entry leaves no device behind.
  par_changes <- check_par3d_args(params)
  id <- do.call(rgl.open, open_args)
  done <- FALSE
  on.exit(if (!done) rgl.close(), add = TRUE)
  set_device_state(material = material, windowOrigin = origin)
  if (any(origin != 0L)) vtk_call(rglvtk_device_move, origin[1], origin[2])
  # rgl's camera: the viewer on the z axis, everything else in the user matrix.
  vtk_call(rglvtk_viewpoint_modify, list(theta = 0, phi = 0, zoom = 1,
                                         fov = 30), TRUE)
  if (!is.null(bg)) do.call(bg3d, as.list(bg))
  apply_par3d(par_changes)
  done <- TRUE
  invisible(id)
}

#' @rdname open3d
#' @export
close3d <- function(dev = cur3d(), silent = TRUE) {
  check_flag(silent, "silent")
  if (!is.numeric(dev) || anyNA(dev)) stop_arg("dev", "must be device ids")
  open <- rglvtk_device_ids()
  bad <- setdiff(dev[dev != 0], open)
  if (length(bad)) stop_arg("dev", sprintf("%s is not an open device", bad[1]))
  for (d in dev[dev != 0]) {
    vtk_call(rglvtk_device_set, as.integer(d))
    vtk_call(rglvtk_device_close, as.integer(d))
    forget_device_state(d)
    if (!silent) message("Closed device ", d)
  }
  invisible(cur3d())
}

#' @rdname open3d
#' @export
cur3d <- function() {
  rgl.cur()
}

#' @rdname open3d
#' @export
set3d <- function(dev, silent = FALSE) {
  rgl.set(dev, silent = silent)
}

#' @rdname open3d
#' @export
clear3d <- function(type = c("shapes", "bboxdeco", "material"), defaults = getr3dDefaults(),
                    subscene = 0) {
  types <- check_clear3d_types(type)
  if (!is.list(defaults)) stop_arg("defaults", "must be a list, as r3dDefaults")
  sub <- if (length(subscene) == 1L && is.atomic(subscene) && is.na(subscene)) {
    0L
  } else {
    check_subscene_id(subscene, "subscene", zero_ok = TRUE)
  }
  if (sub != 0L) existing_subscene(sub, "subscene")
  ensure_device3d()
  for (t in intersect(types, c("shapes", "lights", "bbox"))) {
    if (sub == 0L) vtk_call(rglvtk_clear, t) else vtk_call(rglvtk_subscene_clear, sub, t)
  }
  if ("viewpoint" %in% types) {
    view3d()
    # As rgl's new viewpoint: the observer automatic, no user projection.
    vtk_call(rglvtk_viewpoint_modify, list(observer = NULL, userProjection = diag(4)), FALSE)
    changes <- list()
    if (!is.null(defaults$FOV)) changes$FOV <- defaults$FOV
    if (!is.null(defaults$userMatrix)) changes$userMatrix <- defaults$userMatrix
    if (length(changes)) par3d(changes)
  }
  if ("material" %in% types) {
    set_device_state(material = merge_material3d(material3d_defaults(),
                                                 as.list(defaults$material)))
  }
  if ("background" %in% types) {
    do.call(bg3d, as.list(if (is.null(defaults$bg)) list(color = "white") else defaults$bg))
  }
  invisible(NULL)
}

check_clear3d_types <- function(type) {
  choices <- c("shapes", "lights", "bboxdeco", "background", "material", "viewpoint",
               "userviewpoint", "modelviewpoint", "all", "bbox")
  if (!is.character(type) || length(type) == 0L || anyNA(type)) {
    stop_arg("type", sprintf("must name %s", paste0('"', choices[1:9], '"', collapse = ", ")))
  }
  hit <- pmatch(type, choices, duplicates.ok = TRUE)
  hit[type == "bbox"] <- length(choices)
  if (anyNA(hit)) {
    stop_arg("type", sprintf('must be one of %s, not "%s"',
                             paste0('"', choices[1:9], '"', collapse = ", "),
                             type[is.na(hit)][1]))
  }
  out <- choices[hit]
  if ("all" %in% out) out <- c("shapes", "lights", "bbox", "background", "material", "viewpoint")
  out[out %in% c("bboxdeco", "bbox")] <- "bbox"
  out[out %in% c("userviewpoint", "modelviewpoint")] <- "viewpoint"
  unique(out)
}

#' rgl 1.x's defaults for new devices
#'
#' `r3dDefaults` is the list [open3d()] sets a new device up from, with
#' rgl 1.x's values: `userMatrix` (a rotation by 290 degrees about the x
#' axis: z up, seen from 20 degrees above), `mouseMode`, `FOV` (30), `bg`
#' (white, no fog), `family` (`"sans"`) and `material` (black, with fog).
#' As in rgl, a list called `r3dDefaults` in the global environment
#' overrides entries of it: `getr3dDefaults()` merges the two.
#'
#' @param class,value Optionally, the entry to return (`"material"`), and
#'   within it the value (`"color"`).
#' @return `getr3dDefaults()`: the merged list, or the entry asked for.
#' @examples
#' str(getr3dDefaults())
#' getr3dDefaults("material", "color")
#' @export
getr3dDefaults <- function(class = NULL, value = NULL) {
  result <- r3dDefaults
  if (exists("r3dDefaults", envir = globalenv(), inherits = FALSE)) {
    user <- get("r3dDefaults", envir = globalenv())
    for (n in names(user)) {
      if (is.list(result[[n]])) result[[n]][names(user[[n]])] <- user[[n]] else
        result[[n]] <- user[[n]]
    }
  }
  if (!is.null(class)) result <- result[[class]]
  if (!is.null(result) && !is.null(value)) result <- result[[value]]
  result
}

#' @rdname getr3dDefaults
#' @format A list.
#' @export
r3dDefaults <- list(
  userMatrix = rbind(c(1, 0, 0, 0), c(0, cos(290 * pi / 180), -sin(290 * pi / 180), 0),
                     c(0, sin(290 * pi / 180), cos(290 * pi / 180), 0), c(0, 0, 0, 1)),
  mouseMode = c("none", "trackball", "zoom", "fov", "pull"),
  FOV = 30,
  bg = list(color = "white", fogtype = "none"),
  family = "sans",
  material = list(color = "black", fog = TRUE)
)

#' Save the current device's picture as a PNG file, the rgl 1.x way
#'
#' rgl 1.x's `snapshot3d()`: writes the current device's frame to
#' `filename` as [rgl.snapshot()] does. With `width` and/or `height`, as rgl
#' 1.0.1 does without webshot, the window is resized to that size
#' (`par3d(windowRect = )`: the subscenes' viewports follow as fractions),
#' the snapshot taken, and the window's size put back, also when the
#' snapshot fails.
#'
#' Like [rgl.snapshot()], `snapshot3d()` returns once the file is complete:
#' its value is the file name, to be used at once
#' (`png::readPNG(snapshot3d())`, `knitr::include_graphics(snapshot3d(f))`).
#'
#' @param filename Path of the PNG file; by default a temporary file.
#' @param fmt `"png"`, or a vector format of [rgl.postscript()] (`"pdf"`,
#'   `"svg"`, `"eps"`, `"ps"`, `"tex"`), which rglvtk adds to rgl's `"png"`.
#' @param top As in [rgl.snapshot()].
#' @param ... Ignored (rgl passes them to `webshot2::webshot()`).
#' @param scene Not supported: rglvtk snapshots the current device.
#' @param width,height The snapshot's size in pixels (1 to 8192; the GL's
#'   and the memory's limits apply as for `par3d(windowRect = )`, with an
#'   error naming the argument); `NULL` keeps the window's.
#' @param webshot rgl's WebGL snapshot through webshot2. rglvtk has no
#'   WebGL export yet: `TRUE` gives a note (a message) and the picture is
#'   the device's frame.
#' @return `filename`, invisibly.
#' @examples
#' open3d(windowRect = c(0, 0, 160, 160))
#' spheres3d(0, 0, 0, radius = 1, color = "red")
#' f <- snapshot3d(tempfile(fileext = ".png"))
#' dim(png::readPNG(f))              # complete when snapshot3d() returns
#' g <- snapshot3d(tempfile(fileext = ".png"), width = 300, height = 200)
#' dim(png::readPNG(g))              # 200 x 300
#' par3d("windowRect")               # 160 x 160 again
#' close3d()
#' @export
snapshot3d <- function(filename = tempfile(fileext = ".png"), fmt = "png", top = TRUE, ...,
                       scene, width = NULL, height = NULL, webshot = FALSE) {
  force(filename)
  check_flag(webshot, "webshot")
  if (!missing(scene)) stop_arg("scene", "is not supported: rglvtk snapshots the current device")
  if (!is.null(width)) width <- check_count(width, "width", max = 8192)
  if (!is.null(height)) height <- check_count(height, "height", max = 8192)
  ensure_device3d()
  if (webshot) {
    message("snapshot3d(webshot = TRUE): rglvtk has no WebGL export; using rgl.snapshot()")
  }
  if (!is.null(width) || !is.null(height)) {
    window <- vtk_call(rglvtk_scene)$device
    size <- c(window$width, window$height)
    wanted <- c(if (is.null(width)) size[1] else width, if (is.null(height)) size[2] else height)
    if (any(wanted != size)) {
      dev <- cur3d()
      # Put back on the device resized, whichever is current by then.
      on.exit({
        now <- cur3d()
        if (dev %in% rglvtk_device_ids()) {
          vtk_call(rglvtk_device_set, dev)
          vtk_call(rglvtk_device_resize, size[1], size[2], "windowRect")
          if (now != dev && now %in% rglvtk_device_ids()) vtk_call(rglvtk_device_set, now)
        }
      }, add = TRUE)
      arg <- if (!is.null(width) && wanted[1] != size[1]) "width" else "height"
      vtk_call(rglvtk_device_resize, wanted[1], wanted[2], arg)
    }
  }
  # Vector formats go through GL2PS, as rgl.postscript() (not in rgl 1.0.1).
  if (is.character(fmt) && length(fmt) == 1L && !is.na(fmt) &&
      tolower(fmt) %in% c("pdf", "svg", "eps", "ps", "tex")) {
    rgl.postscript(filename, fmt = tolower(fmt))
    return(invisible(filename))
  }
  rgl.snapshot(filename, fmt = fmt, top = top)
  invisible(filename)
}

# --- per-device state of the *3d layer ------------------------------------------
# What rgl keeps in its device and rglvtk's model does not hold: the
# persistent material and the par3d() values that only R reads.

device_states <- new.env(parent = emptyenv())

par3d_state_defaults <- function() {
  list(material = material3d_defaults(), mouseMode = r3dDefaults$mouseMode,
       cex = 1, family = "sans", font = 1L,
       useFreeType = TRUE)
}

device_state <- function(dev = rgl.cur()) {
  key <- as.character(dev)
  state <- device_states[[key]]
  if (is.null(state)) {
    state <- par3d_state_defaults()
    device_states[[key]] <- state
  }
  state
}

set_device_state <- function(..., dev = rgl.cur()) {
  state <- device_state(dev)
  changes <- list(...)
  state[names(changes)] <- changes
  device_states[[as.character(dev)]] <- state
  invisible(state)
}

forget_device_state <- function(dev) {
  key <- as.character(dev)
  if (exists(key, envir = device_states, inherits = FALSE)) rm(list = key, envir = device_states)
}

# The *3d functions open a device the rgl 1.x way when none is open.
ensure_device3d <- function() {
  if (rglvtk_device_cur() == 0L) open3d()
  invisible(rglvtk_device_cur())
}

# The window size of rgl's windowRect = c(left, top, right, bottom).
window_size <- function(rect, name) {
  if (!is.numeric(rect) || !length(rect) %in% c(2L, 4L) || anyNA(rect) || any(!is.finite(rect))) {
    stop_arg(name, "must be c(left, top, right, bottom) in pixels")
  }
  if (length(rect) == 2L) rect <- c(0, 0, rect)
  size <- round(rect[3:4] - rect[1:2])
  if (any(size < 1) || any(size > 8192)) {
    stop_arg(name, "must give a width and height between 1 and 8192 pixels")
  }
  as.integer(size)
}
