#' Open, select and close RGL devices
#'
#' An RGL device is a window with its own 3D scene. Several devices can be
#' open at once; one of them is current, and shape, environment and export
#' functions act on it. Device ids are positive integers that are never
#' reused within an R session.
#'
#' `rgl.open()` opens a new device and makes it current. Its scene starts as
#' RGL's did: a black background, one headlight (see [rgl.light()]) and the
#' viewpoint `theta = 0, phi = 15` with a 90 degree field of view (RGL's first
#' view; [rgl.viewpoint()]'s own default is 60). `rgl.close()` closes
#' the current device; the most recently opened remaining device becomes
#' current. `rgl.cur()` returns the id of the current device, 0 when none is
#' open. `rgl.set()` makes another open device current. `rgl.quit()` closes all
#' devices and releases every window, OpenGL context and X connection
#' (including a private Xvfb, see below).
#'
#' @section Headless use:
#' Where `DISPLAY` names a reachable X server with GLX, devices are shown
#' there in a window (unless `offscreen = TRUE`). Without one -- `DISPLAY`
#' unset, an unreachable or broken display, no GLX -- rglvtk starts a private
#' `Xvfb` (from the Debian package `xvfb`) on a free display number and
#' renders offscreen on it, so [rgl.snapshot()] works on a headless server.
#' The private server stops with `rgl.quit()`, when the package is unloaded and
#' when R exits. `options(rglvtk.xvfb = path)` names the `Xvfb` program.
#'
#' `options(rglvtk.display = )` chooses the display: unset, `DISPLAY` is
#' used and a display that cannot be used falls back to the private server
#' with a warning that says why; `"private"` uses the private server even
#' where a display exists (reproducible pictures); the name of a display
#' (`":0"`) uses that one, and one that cannot be used is an error.
#'
#' An X server that accepts connections but never answers (a stopped server,
#' a stalled `ssh -X` tunnel) would make the connection wait for ever, so
#' rglvtk gives it `options(rglvtk.display.timeout = 5)` seconds to answer
#' (a forked child process tries first and is stopped when the time is up);
#' then it is a display that cannot be used. The child holds its connection
#' until R has its own, so that a server that resets when its last client
#' leaves (`Xvfb` without `-noreset`, as `xvfb-run` starts it) does not reset
#' between the two.
#'
#' @section Memory:
#' Under Mesa's software renderer (llvmpipe) a frame allocates and frees
#' several megabytes of working memory in small blocks. The first
#' `rgl.open()` of a session sets glibc's trim threshold (`mallopt(M_TRIM_THRESHOLD)`)
#' to 64 MB and its mmap threshold (`M_MMAP_THRESHOLD`) to 32 MB, the values
#' glibc itself reaches once a session has freed a large vector, so that
#' this memory is reused rather than handed back to the system and faulted
#' in again every frame (a quarter of a frame's CPU time for 1e6 points in a
#' fresh session). Up to 64 MB of freed memory may then stay with the R
#' process; rglvtk gives it back when a device closes.
#'
#' @section Forked processes:
#' A child made by `fork()` -- [parallel::mclapply()], for one -- shares the
#' parent's connection to the X server, so it must never draw on the parent's
#' devices: in a child, the devices inherited from the parent are not there
#' (`rgl.cur()` is 0, `rgl.quit()` and `rgl.close()` leave the parent's
#' devices and server alone), and `rgl.open()` opens the child's own
#' connection, with its own private `Xvfb` where one is needed (it stops when
#' the child ends). Rendering frames in parallel with `mclapply()` works so,
#' and the parent's devices keep working.
#'
#' @param width,height Window size in pixels (1 to 8192).
#' @param offscreen `NA` (the default) shows a window where a display exists
#'   and renders offscreen otherwise; `TRUE` never shows a window; `FALSE`
#'   requires a display and is an error without one.
#' @param interactor Mouse navigation of a shown window: `"rgl"` (the
#'   default, the thesis's: left drag turns the viewpoint -- horizontally
#'   `theta`, vertically `phi` --, middle drag changes the field of view,
#'   right drag and the wheel zoom, dragging up or turning the wheel forward
#'   magnifying, the zoom factor in rgl's steps (\eqn{e^{0.02}}{e^0.02} a pixel,
#'   5 percent a click); it edits the viewpoint, so [rgl.scene()]
#'   reports it), or one of VTK's camera styles `"trackball"`, `"joystick"`,
#'   `"terrain"` (these move the camera directly, and the next change of the
#'   scene frames it from the viewpoint again). Offscreen devices have none.
#'   `par3d(mouseMode = )` gives buttons rgl's modes instead ([mouseMode]).
#' @param quality A preset of [rgl.quality()] (`"draft"`, `"default"`,
#'   `"best"`) or a list of settings.
#' @param which Id of an open device.
#' @param silent Classic RGL's flag for setting the current device without
#'   raising its window; rglvtk never raises a window on `rgl.set()`, so it
#'   only needs to be `TRUE` or `FALSE`.
#' @return `rgl.open()`: the new device's id, invisibly. `rgl.close()`: the id
#'   of the device that is current afterwards (0 if none), invisibly.
#'   `rgl.cur()`: the current device's id, or 0. `rgl.set()`: the previously
#'   current id, invisibly. `rgl.quit()`: `NULL`, invisibly.
#' @seealso [rgl.snapshot()]
#' @examples
#' a <- rgl.open(width = 200, height = 150, offscreen = TRUE)
#' b <- rgl.open(width = 200, height = 150, offscreen = TRUE)
#' rgl.cur()         # b
#' rgl.set(a)
#' rgl.cur()         # a
#' rgl.close()       # closes a; b is current again
#' rgl.quit()
#' rgl.cur()         # 0
#' @name rgl.open
NULL

#' @rdname rgl.open
#' @export
rgl.open <- function(width = 512, height = 512, offscreen = NA, interactor = "rgl",
                     quality = "default") {
  width <- check_count(width, "width", max = 8192)
  height <- check_count(height, "height", max = 8192)
  offscreen <- check_flag(offscreen, "offscreen", na_ok = TRUE)
  interactor <- check_choice(interactor, "interactor", c("rgl", "trackball", "joystick", "terrain"))
  settings <- check_quality(quality_preset(quality))
  info <- ensure_display(offscreen)
  hidden <- isTRUE(offscreen) || info$private
  id <- vtk_call(rglvtk_device_open, width, height, hidden, interactor)
  vtk_call(rglvtk_quality_set, settings)
  invisible(id)
}

#' @rdname rgl.open
#' @export
rgl.close <- function() {
  id <- rglvtk_device_cur()
  if (id == 0L) stop("no device is open", call. = FALSE)
  vtk_call(rglvtk_device_close, id)
  invisible(rglvtk_device_cur())
}

#' @rdname rgl.open
#' @export
rgl.cur <- function() {
  vtk_call(rglvtk_device_cur)
}

#' @rdname rgl.open
#' @export
rgl.set <- function(which, silent = FALSE) {
  id <- check_count(which, "which")
  check_flag(silent, "silent")
  open <- rglvtk_device_ids()
  if (!id %in% open) {
    stop(sprintf("'which' %d is not an open device (open: %s)", id,
                 if (length(open)) paste(open, collapse = ", ") else "none"), call. = FALSE)
  }
  previous <- rglvtk_device_cur()
  vtk_call(rglvtk_device_set, id)
  invisible(previous)
}

#' @rdname rgl.open
#' @export
rgl.quit <- function() {
  vtk_call(rglvtk_quit)
  invisible(NULL)
}
