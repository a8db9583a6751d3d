# --- mouse modes: par3d("mouseMode") ------------------------------------------
# The modes live in the device (C++), per subscene that handles the mouse
# (up its "inherit" mouse embeddings, as in rgl). par3d() reads and sets them
# through these two functions, for the current device and subscene.

mouse_buttons <- c("none", "left", "right", "middle", "wheel")

# The named modes of the current subscene, with rgl's names.
mouse_mode_read <- function() {
  stats::setNames(vtk_call(rglvtk_mouse_modes, currentSubscene3d(), FALSE), mouse_buttons)
}

# Sets the modes `mode` (checked by check_mouse_mode()) of the current
# subscene: named entries set those buttons, unnamed ones the buttons in
# rgl's order (none, left, right, middle, wheel).
mouse_mode_apply <- function(mode) {
  buttons <- if (is.null(names(mode))) mouse_buttons[seq_along(mode)] else names(mode)
  sub <- currentSubscene3d()
  for (i in seq_along(mode)) {
    vtk_call(rglvtk_mouse_set_mode, sub, match(buttons[i], mouse_buttons) - 1L, mode[[i]])
  }
  invisible()
}

# Runs f() with device `dev` and its subscene `subscene` current.
with_subscene <- function(dev, subscene, f) {
  dev <- check_count(dev, "dev")
  if (!dev %in% rglvtk_device_ids()) stop_arg("dev", sprintf("%d is not an open device", dev))
  with_device(dev, function() {
    sub <- existing_subscene(subscene, "subscene")
    current <- vtk_call(rglvtk_subscene_current, FALSE)
    if (sub != current) {
      vtk_call(rglvtk_subscene_use, sub)
      on.exit(vtk_call(rglvtk_subscene_use, current), add = TRUE)
    }
    f(sub)
  })
}

# --- R callbacks ("user" mode) --------------------------------------------------
# Kept here by device, the subscene whose mouse handlers take the events
# (rglvtk_mouse_master) and button; run from R's event loop by
# run_mouse_callbacks(), which api.cpp calls after VTK has handled the X
# events, and which the waiting loops of rgl.select() and identify3d() call.

mouse_callbacks <- new.env(parent = emptyenv())

callback_key <- function(dev, master, button) paste(dev, master, button, sep = ":")

check_callback <- function(f, name) {
  if (!is.null(f) && !is.function(f)) stop_arg(name, "must be a function or NULL")
  f
}

check_mouse_button <- function(button, max = 4L) {
  if (!is.numeric(button) || length(button) != 1L || is.na(button) || button != round(button) ||
      button < 0 || button > max) {
    stop_arg("button", sprintf("must be one of 0 (no button), 1 (left), 2 (right), 3 (middle)%s",
                               if (max >= 4L) " or 4 (wheel)" else ""))
  }
  as.integer(button)
}

set_callbacks <- function(dev, subscene, button, fns, mode = "user") {
  with_subscene(dev, subscene, function(sub) {
    master <- vtk_call(rglvtk_mouse_master, sub)
    key <- callback_key(rgl.cur(), master, button)
    if (is.null(fns)) {
      if (exists(key, envir = mouse_callbacks, inherits = FALSE)) rm(list = key, envir = mouse_callbacks)
    } else {
      assign(key, fns, envir = mouse_callbacks)
    }
    if (!is.null(mode)) vtk_call(rglvtk_mouse_set_mode, sub, button, mode)
  })
}

get_callbacks <- function(dev, subscene, button) {
  with_subscene(dev, subscene, function(sub) {
    key <- callback_key(rgl.cur(), vtk_call(rglvtk_mouse_master, sub), button)
    mouse_callbacks[[key]]
  })
}

#' User callbacks on mouse events
#'
#' rgl 1.x's `rgl.setMouseCallbacks()` and friends: R functions that run
#' when the mouse is used in a shown window. Setting callbacks on a button
#' sets its mouse mode to `"user"` (see [par3d()]'s `mouseMode`); they belong
#' to the subscene that handles the mouse for `subscene` (up its `"inherit"`
#' mouse embeddings, as in rgl). `begin(x, y)` runs when the button is
#' pressed, `update(x, y)` as the mouse moves with it held, `end()` when it is
#' released; `x` and `y` are pixels in the subscene's viewport from its top
#' left. Button 0 is the mouse moving with no button pressed: `begin` runs
#' the first time it moves in the subscene, then `update`; `end` never runs.
#' The wheel's `rotate(away)` gets 1 when the wheel is pushed away by one
#' click and 2 when it is pulled; callbacks set on button 4 without a
#' `rotate` run `begin`, `update`, `end` for each click.
#'
#' The functions run from R's event loop -- while R waits at the prompt, in
#' [Sys.sleep()], at R's checks for interrupts during a long computation (as
#' tcltk's callbacks do), or in the waiting loops of [select3d()] and
#' [identify3d()] -- never from inside VTK's event processing, so they may
#' call any rglvtk function. Updates arrive at the pace R takes them: when a callback is
#' slower than the mouse, it sees the latest position rather than each one.
#' An error in a callback becomes a warning; the window keeps working.
#'
#' `setUserCallbacks()` is rgl 1.x's front end for both kinds, taking the
#' button by name (`"none"`, `"left"`, `"right"`, `"middle"` or `"center"`,
#' `"wheel"`) or number and functions or names of functions. rglvtk has no
#' WebGL scene (`scene3d()`, `rglwidget()`), so `javascript`, `scene` and
#' `applyToScene` have no effect and the callbacks go to the current device.
#'
#' @param button 0 (no button), 1 (left), 2 (right), 3 (middle) or 4 (wheel).
#' @param begin,update,end,rotate Functions, or `NULL` for none.
#' @param dev,subscene The device and subscene.
#' @param javascript,scene,applyToScene Accepted for rgl's signature; no
#'   effect (see Details).
#' @param applyToDev Whether to install the callbacks on the current device.
#' @return The set functions return `NULL` invisibly.
#'   `rgl.getMouseCallbacks()`: a list of `begin`, `update`, `end` (each a
#'   function or `NULL`). `rgl.getWheelCallback()`: the function or `NULL`.
#' @seealso [par3d()] for the built-in mouse modes, [select3d()], [identify3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' points3d(rnorm(20), rnorm(20), rnorm(20))
#' clicks <- 0
#' rgl.setMouseCallbacks(1, begin = function(x, y) clicks <<- clicks + 1)
#' par3d("mouseMode")[["left"]]          # "user"
#' names(rgl.getMouseCallbacks(1))
#' rgl.setWheelCallback(function(away) cat(if (away == 1) "away\n" else "towards\n"))
#' if (interactive()) {
#'   # Click the window, then look at `clicks`.
#' }
#' close3d()
#' @name rgl.setMouseCallbacks
NULL

#' @rdname rgl.setMouseCallbacks
#' @export
rgl.setMouseCallbacks <- function(button, begin = NULL, update = NULL, end = NULL,
                                  dev = cur3d(), subscene = currentSubscene3d(dev)) {
  button <- check_mouse_button(button)
  fns <- list(begin = check_callback(begin, "begin"), update = check_callback(update, "update"),
              end = check_callback(end, "end"))
  if (missing(dev)) dev <- cur3d()
  if (dev == 0L) stop_arg("dev", "is 0: no device is open")
  set_callbacks(dev, subscene, button, fns)
  invisible(NULL)
}

#' @rdname rgl.setMouseCallbacks
#' @export
rgl.getMouseCallbacks <- function(button, dev = cur3d(), subscene = currentSubscene3d(dev)) {
  button <- check_mouse_button(button)
  if (dev == 0L) stop_arg("dev", "is 0: no device is open")
  fns <- get_callbacks(dev, subscene, button)
  if (is.null(fns)) list(begin = NULL, update = NULL, end = NULL) else fns
}

#' @rdname rgl.setMouseCallbacks
#' @export
rgl.setWheelCallback <- function(rotate = NULL, dev = cur3d(), subscene = currentSubscene3d(dev)) {
  check_callback(rotate, "rotate")
  if (dev == 0L) stop_arg("dev", "is 0: no device is open")
  set_callbacks(dev, subscene, "rotate", if (is.null(rotate)) NULL else list(rotate = rotate),
                mode = NULL)
  with_subscene(dev, subscene, function(sub) vtk_call(rglvtk_mouse_set_mode, sub, 4L, "user"))
  invisible(NULL)
}

#' @rdname rgl.setMouseCallbacks
#' @export
rgl.getWheelCallback <- function(dev = cur3d(), subscene = currentSubscene3d(dev)) {
  if (dev == 0L) stop_arg("dev", "is 0: no device is open")
  get_callbacks(dev, subscene, "rotate")$rotate
}

#' @rdname rgl.setMouseCallbacks
#' @export
setUserCallbacks <- function(button = NULL, begin = NULL, update = NULL, end = NULL,
                             rotate = NULL, javascript = NULL, subscene = rootSubscene(),
                             scene = NULL, applyToScene = TRUE, applyToDev = TRUE) {
  check_flag(applyToScene, "applyToScene")
  check_flag(applyToDev, "applyToDev")
  env <- parent.frame()
  as_function <- function(f, name) {
    if (is.character(f) && length(f) == 1L && !is.na(f)) {
      found <- get0(f, envir = env, mode = "function")
      if (is.null(found)) stop_arg(name, sprintf("names no function: \"%s\"", f))
      return(found)
    }
    check_callback(f, name)
  }
  fns <- list(begin = as_function(begin, "begin"), update = as_function(update, "update"),
              end = as_function(end, "end"), rotate = as_function(rotate, "rotate"))
  if (is.null(button)) return(invisible(NULL))
  if (is.character(button)) {
    names <- c(none = 0L, left = 1L, right = 2L, middle = 3L, center = 3L, wheel = 4L)
    if (length(button) != 1L || !button %in% names(names)) {
      stop_arg("button", "must be \"none\", \"left\", \"right\", \"middle\", \"center\" or \"wheel\"")
    }
    button <- names[[button]]
  }
  button <- check_mouse_button(button)
  if (!is.null(fns$rotate) && button != 4L) stop_arg("rotate", "can only be set on the wheel")
  if (!applyToDev) return(invisible(NULL))
  dev <- cur3d()
  if (dev == 0L) return(invisible(NULL))
  if (!is.null(fns$rotate)) rgl.setWheelCallback(fns$rotate, dev = dev, subscene = subscene)
  fns$rotate <- NULL
  if (any(vapply(fns, is.function, logical(1)))) {
    rgl.setMouseCallbacks(button, fns$begin, fns$update, fns$end, dev = dev, subscene = subscene)
  }
  invisible(NULL)
}

# Takes the queued mouse events and runs their callbacks. Called by api.cpp
# from R's input handler (after VTK's event processing has returned) and by
# the waiting loops; never re-entered (a callback's own rglvtk calls queue
# events that this loop takes next).
mouse_callbacks_running <- new.env(parent = emptyenv())

run_mouse_callbacks <- function() {
  if (isTRUE(mouse_callbacks_running$on)) return(invisible(0L))
  mouse_callbacks_running$on <- TRUE
  on.exit(mouse_callbacks_running$on <- FALSE)
  ran <- 0L
  # Ctrl-C during a callback stops the callbacks; api.cpp then raises it
  # again once R's event loop has them behind it, so that it reaches the
  # code that was waiting (Sys.sleep(), a loop), not only the callback.
  interrupted <- tryCatch({
    repeat {
      ev <- tryCatch(rglvtk_mouse_take(), error = function(e) NULL)
      if (is.null(ev) || !length(ev$kind)) break
      for (i in seq_along(ev$kind)) {
        ran <- ran + run_one_callback(ev$dev[i], ev$subscene[i], ev$button[i], ev$kind[i],
                                      ev$x[i], ev$y[i], ev$direction[i])
      }
    }
    FALSE
  }, interrupt = function(e) TRUE)
  attr(ran, "interrupted") <- interrupted
  invisible(ran)
}

run_one_callback <- function(dev, sub, button, kind, x, y, direction) {
  call_safely <- function(f, what, ...) {
    if (!is.function(f)) return(0L)
    # A callback may close its device (or another one): the rest of that
    # drag's events, taken from X before, are for a window that is gone.
    if (!dev %in% rglvtk_device_ids()) return(0L)
    tryCatch(f(...), error = function(e) {
      warning(sprintf("the mouse %s callback of device %d failed: %s", what, dev,
                      conditionMessage(e)), call. = FALSE)
    })
    1L
  }
  fns <- mouse_callbacks[[callback_key(dev, sub, button)]]
  switch(kind,
    begin = call_safely(fns$begin, "begin", x, y),
    update = call_safely(fns$update, "update", x, y),
    end = call_safely(fns$end, "end"),
    wheel = {
      rotate <- mouse_callbacks[[callback_key(dev, sub, "rotate")]]$rotate
      if (is.function(rotate)) {
        call_safely(rotate, "wheel", direction)
      } else {
        # rgl: without a rotate callback, a click runs the wheel button's
        # begin, update and end, 10 pixels up (away) or down from the centre.
        call_safely(fns$begin, "begin", x, y) +
          call_safely(fns$update, "update", x, y + if (direction == 1L) -10L else 10L) +
          call_safely(fns$end, "end")
      }
    },
    0L)
}

#' Mouse modes
#'
#' What each mouse button and the wheel do in a shown window, set with
#' `par3d(mouseMode = )` for the current subscene (and the subscenes that
#' inherit its mouse handlers) and read with `par3d("mouseMode")`: a vector
#' `c(none, left, right, middle, wheel)` of rgl 1.x's modes, where `none` is
#' the mouse moving with no button pressed. Each mode changes the
#' subscene's viewpoint in the model, as rgl's do (so [par3d()] and
#' [rgl.scene()] report what the user did), and the subscenes listening to
#' it (`mfrow3d(sharedMouse = TRUE)`) follow:
#'
#' * `"trackball"`: turns the scene like a ball under the pointer.
#' * `"xAxis"`, `"yAxis"`, `"zAxis"`: turn it about that axis of the data,
#'   by horizontal motion.
#' * `"polar"`: turns the scene in azimuth and elevation about the data's
#'   own axes, as rgl 1.0.1 does: each subscene keeps a polar position
#'   (from 0, 0) that drags move on, and the user matrix is the one without
#'   it times `rot(phi, x) %*% rot(-theta, y)` of that position.
#' * `"zoom"`: dragging up zooms out, down zooms in (`par3d("zoom")`
#'   changes by a factor `exp(0.02)` a pixel).
#' * `"fov"`: dragging up narrows the field of view, 180 degrees for the
#'   viewport's height.
#' * `"selecting"`: drags a selection rectangle, for [select3d()].
#' * `"user"`: runs R callbacks ([rgl.setMouseCallbacks()]).
#' * `"none"`: nothing.
#' * Wheel only: `"pull"` (pushing the wheel away zooms out by 5 percent a
#'   click) and `"push"` (the reverse). A button mode on the wheel acts as a
#'   10 pixel drag from the centre of the viewport.
#'
#' [open3d()] starts with rgl's modes (`r3dDefaults$mouseMode`: left
#' `"trackball"`, right `"zoom"`, middle `"fov"`, wheel `"pull"`). A device
#' from [rgl.open()] starts with its own navigation (`interactor`: the
#' thesis's drags by default, or one of VTK's styles) on every button;
#' `par3d("mouseMode")` reports it by rgl's closest names (`"polar"`,
#' `"zoom"`, `"fov"`, `"pull"`), and setting a mode replaces it for that
#' button. A viewpoint that is not interactive ([view3d()]'s `interactive =
#' FALSE`) takes no mouse input. Offscreen devices keep their modes but
#' have no mouse.
#'
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' par3d("mouseMode")
#' par3d(mouseMode = c(left = "polar", wheel = "push"))
#' par3d("mouseMode")
#' close3d()
#' @name mouseMode
NULL
