# Mouse modes (par3d("mouseMode")) and R callbacks on a shown window, driven
# by synthetic X events (xdotool) on a private X server; and their state
# without a window.

test_that("par3d() reads and sets mouse modes per button, by name or whole", {
  close_all()
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  expect_identical(unname(par3d("mouseMode")), r3dDefaults$mouseMode)
  expect_named(par3d("mouseMode"), c("none", "left", "right", "middle", "wheel"))
  par3d(mouseMode = c(left = "polar", wheel = "push"))
  expect_identical(unname(par3d("mouseMode")), c("none", "polar", "zoom", "fov", "push"))
  old <- par3d(mouseMode = c("none", "xAxis", "yAxis", "zAxis", "pull"))
  expect_identical(unname(old$mouseMode), c("none", "polar", "zoom", "fov", "push"))
  expect_identical(unname(par3d("mouseMode")), c("none", "xAxis", "yAxis", "zAxis", "pull"))
  expect_error(par3d(mouseMode = "wiggle"), "'mouseMode'")
  expect_identical(unname(par3d("mouseMode")), c("none", "xAxis", "yAxis", "zAxis", "pull"))
  # A subscene inheriting the mouse shares its parent's modes; "replace" has its own.
  inherit <- newSubscene3d(mouseMode = "inherit")
  own <- newSubscene3d(mouseMode = "replace", parent = rootSubscene())
  par3d(mouseMode = c(left = "selecting"), subscene = inherit)
  expect_identical(par3d("mouseMode", subscene = rootSubscene())[["left"]], "selecting")
  par3d(mouseMode = c(left = "fov"), subscene = own)
  expect_identical(par3d("mouseMode", subscene = own)[["left"]], "fov")
  expect_identical(par3d("mouseMode", subscene = rootSubscene())[["left"]], "selecting")
})

test_that("an rgl.open() device reports its own navigation by rgl's closest names", {
  close_all()
  rgl.open(64, 64, offscreen = TRUE)
  on.exit(rgl.close())
  expect_identical(unname(par3d("mouseMode")), c("none", "polar", "zoom", "fov", "pull"))
})

test_that("callbacks are stored per button and set the 'user' mode", {
  close_all()
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  b <- function(x, y) NULL
  e <- function() NULL
  rgl.setMouseCallbacks(2, begin = b, end = e)
  expect_identical(par3d("mouseMode")[["right"]], "user")
  got <- rgl.getMouseCallbacks(2)
  expect_identical(got$begin, b)
  expect_null(got$update)
  expect_identical(got$end, e)
  expect_null(rgl.getMouseCallbacks(1)$begin)
  r <- function(away) NULL
  rgl.setWheelCallback(r)
  expect_identical(rgl.getWheelCallback(), r)
  expect_identical(par3d("mouseMode")[["wheel"]], "user")
  rglupdate <- function(x, y) NULL
  setUserCallbacks("middle", update = "rglupdate")
  expect_identical(rgl.getMouseCallbacks(3)$update, rglupdate)
  expect_error(rgl.setMouseCallbacks(5, begin = b), "'button'")
  expect_error(rgl.setMouseCallbacks(1, begin = "b"), "'begin'")
  expect_error(setUserCallbacks("left", rotate = r), "'rotate'")
  expect_error(setUserCallbacks("thumb", begin = b), "'button'")
})

# Code for run_r(): a shown 300 x 300 device and xdotool helpers (pixel
# positions from the window's top left; each call waits for xdotool, then
# lets R's event loop serve the events).
window_code <- function(open = "open3d(windowRect = c(0, 0, 300, 300), offscreen = FALSE)") {
  c(open,
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "settle <- function() for (i in 1:10) { Sys.sleep(0.03); invisible(rgl.cur()) }",
    "xdo <- function(...) { system(paste('xdotool', sprintf(...))); settle() }",
    "drag <- function(b, from, to) xdo(paste('mousemove --window %1$s %2$d %3$d mousedown %6$d',",
    "  'mousemove --window %1$s %4$d %5$d mouseup %6$d'), win, from[1], from[2], to[1], to[2], b)",
    "wheel <- function(b) xdo('mousemove --window %s 150 150 click %d', win, b)",
    "show <- function(...) cat(..., '\\n')")
}

test_that("each mouse mode changes the camera as rgl's does", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(window_code(),
    "points3d(rnorm(50), rnorm(50), rnorm(50))",
    # trackball: 50 px right of the centre turns about the screen's y axis
    # by the angle between rgl's trackball vectors, 21.2 degrees.
    "u0 <- par3d('userMatrix'); drag(1, c(150, 150), c(200, 150))",
    "d <- par3d('userMatrix') %*% t(u0)",
    "show('trackball', round(c(d[1, 3], d[2, 2], d[1, 2]), 3))",
    # right: zoom, 30 px up multiplies rgl's zoom by exp(0.6).
    "drag(3, c(150, 150), c(150, 120)); show('zoom', round(par3d('zoom'), 3))",
    # middle: fov, 30 px up of 300 narrows it by 18 degrees.
    "drag(2, c(150, 150), c(150, 120)); show('fov', round(par3d('FOV'), 3))",
    # wheel pull: away (button 4) zooms out by 5 percent, pulled back in.
    "par3d(zoom = 1); wheel(4); show('pull', round(par3d('zoom'), 4))",
    "wheel(5); show('back', round(par3d('zoom'), 4))",
    "par3d(mouseMode = c(wheel = 'push')); wheel(4); show('push', round(par3d('zoom'), 4))",
    # axis modes turn about the data's axis by rgl's horizontal measure (20.7 degrees).
    "par3d(userMatrix = diag(4), mouseMode = c(left = 'zAxis')); drag(1, c(150, 150), c(200, 150))",
    "m <- par3d('userMatrix'); show('zAxis', round(c(m[2, 1], m[3, 3]), 3))",
    "par3d(userMatrix = diag(4), mouseMode = c(left = 'xAxis')); drag(1, c(150, 150), c(200, 150))",
    "m <- par3d('userMatrix'); show('xAxis', round(c(m[3, 2], m[1, 1]), 3))",
    # polar: 50 px right is asin(1/3) of azimuth, then 50 px up as much of
    # elevation, each on the right of the user matrix (measured in rgl 1.0.1).
    "U <- r3dDefaults$userMatrix; a <- asin(1/3) * 180 / pi; orbit <- rglvtk:::orbit_matrix",
    "par3d(userMatrix = U, mouseMode = c(left = 'polar'))",
    "drag(1, c(150, 150), c(200, 150)); m1 <- par3d('userMatrix')",
    "drag(1, c(150, 150), c(150, 100)); m2 <- par3d('userMatrix')",
    "show('polar', max(abs(m1 - U %*% orbit(-a, 0))) < 1e-6, max(abs(m2 - U %*% orbit(-a, a))) < 1e-6)",
    # none: nothing moves; a non-interactive view takes no input.
    "par3d(mouseMode = c(left = 'none')); u <- par3d('userMatrix'); drag(1, c(100, 100), c(250, 200))",
    "show('none', isTRUE(all.equal(u, par3d('userMatrix'))))",
    "par3d(mouseMode = c(right = 'zoom')); z <- par3d('zoom'); view3d(interactive = FALSE)",
    "z <- par3d('zoom'); drag(3, c(150, 150), c(150, 100)); show('fixed', par3d('zoom') == z)",
    "show('alive')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  out <- res$output
  expect_match(out, "trackball 0.362 1 0", info = out)
  expect_match(out, "zoom 1.822", info = out)
  expect_match(out, "fov 12", info = out)
  expect_match(out, "pull 1.05\\b", info = out)
  expect_match(out, "back 1\\b", info = out)
  expect_match(out, "push 0.9524", info = out)
  expect_match(out, "zAxis 0.354 1", info = out)
  expect_match(out, "xAxis 0.354 1", info = out)
  expect_match(out, "polar TRUE TRUE", info = out)
  expect_match(out, "none TRUE", info = out)
  expect_match(out, "fixed TRUE", info = out)
  expect_match(out, "alive", info = out)
})

test_that("callbacks see begin, update, end from R's event loop; errors become warnings", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(window_code(),
    "points3d(rnorm(50), rnorm(50), rnorm(50))",
    "seen <- character()",
    "note <- function(...) seen <<- c(seen, paste(...))",
    "rgl.setMouseCallbacks(1, begin = function(x, y) note('begin', x, y),",
    "  update = function(x, y) note('update', x, y), end = function() note('end'))",
    "u <- par3d('userMatrix')",
    "drag(1, c(100, 120), c(140, 160))",
    "show('seq', paste(unique(sub(' .*', '', seen)), collapse = ','))",
    "show('first', seen[1], '| last update', tail(grep('update', seen, value = TRUE), 1))",
    "show('camera still', isTRUE(all.equal(u, par3d('userMatrix'))))",
    # the wheel: rotate gets 1 away, 2 towards
    "rgl.setWheelCallback(function(away) note('wheel', away)); seen <- character()",
    "wheel(4); wheel(5); show('wheel', paste(seen, collapse = ','))",
    # no button: begin once, then updates
    "rgl.setMouseCallbacks(0, begin = function(x, y) note('hover-begin'),",
    "  update = function(x, y) note('hover', x, y)); seen <- character()",
    "xdo('mousemove --window %s 10 10', win); xdo('mousemove --window %s 60 70', win)",
    "show('hover', seen[1], tail(seen, 1), sum(seen == 'hover-begin'))",
    "rgl.setMouseCallbacks(0)",
    # an error in a callback: a warning, and the next callback still runs
    "rgl.setMouseCallbacks(3, begin = function(x, y) stop('boom'))",
    "drag(2, c(150, 150), c(160, 160))",
    "seen <- character(); drag(1, c(100, 120), c(110, 130))",
    "show('after error', seen[1])",
    # events that an API call took off the X connection (rgl.cur() here) run
    # too, woken by the package's own pipe: nothing is left readable on the
    # socket
    "seen <- character(); xdo('mousemove --window %s 100 120 click 1', win)",
    "system(sprintf('xdotool mousemove --window %s 101 121 click 1', win))",
    "t0 <- Sys.time(); while (Sys.time() - t0 < 0.2) invisible(rgl.cur()); Sys.sleep(0.3)",
    "show('drained', sum(grepl('^begin', seen)))",
    # Ctrl-C during a callback reaches the code that was waiting, not only
    # the callback (R_tryEval's context would drop it).
    "rgl.setMouseCallbacks(1, begin = function(x, y) {",
    "  tools::pskill(Sys.getpid(), tools::SIGINT); Sys.sleep(0.5); note('not stopped') })",
    "seen <- character()",
    "r <- tryCatch({ system(sprintf('xdotool mousemove --window %s 100 120 click 1', win))",
    "  for (i in 1:60) Sys.sleep(0.05); 'not interrupted' }, interrupt = function(e) 'interrupted')",
    "show('callback interrupt', r, length(seen))",
    "show('alive')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  out <- res$output
  expect_match(out, "seq begin,update,end", info = out)
  # Pixel positions in the viewport from its top left, as X reports them.
  expect_match(out, "first begin 100 120 \\| last update update 140 160", info = out)
  expect_match(out, "camera still TRUE", info = out)
  expect_match(out, "wheel wheel 1,wheel 2", info = out)
  expect_match(out, "hover hover-begin hover 60 70 1", info = out)
  expect_match(out, "the mouse begin callback of device 1 failed: boom", info = out)
  expect_match(out, "after error begin 100 120", info = out)
  expect_match(out, "drained 2", info = out)
  expect_match(out, "callback interrupt interrupted 0", info = out)
  expect_match(out, "alive", info = out)
})

test_that("a begin callback that closes its device gets no update or end from that drag", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(window_code(),
    "seen <- character()",
    "note <- function(...) seen <<- c(seen, paste(...))",
    "rgl.setMouseCallbacks(1, begin = function(x, y) { note('begin'); close3d() },",
    "  update = function(x, y) note('update'), end = function() note('end'))",
    # One xdotool call: the whole drag is queued before the begin callback runs.
    "system(sprintf(paste('xdotool mousemove --window %1$s 100 120 mousedown 1',",
    "  'mousemove --window %1$s 140 160 mousemove --window %1$s 150 170 mouseup 1'), win))",
    "Sys.sleep(0.3); for (i in 1:20) { Sys.sleep(0.03); invisible(rgl.dev.list()) }",
    "show('seen', paste(seen, collapse = ','), '| devices', length(rgl.dev.list()))"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "seen begin | devices 0", fixed = TRUE, info = res$output)
})

test_that("rgl modes and the device's own navigation share a window, per button", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(window_code("rgl.open(300, 300, offscreen = FALSE)"),
    "rgl.viewpoint(fov = 60); points3d(rnorm(50), rnorm(50), rnorm(50))",
    # the thesis's left drag: 60 of 300 px turns theta by 36 degrees
    "drag(1, c(100, 150), c(160, 150)); show('thesis', rgl.scene()$viewpoint$theta)",
    # an rgl mode on the middle button only; the left keeps the thesis's drag
    "par3d(mouseMode = c(middle = 'fov')); drag(2, c(150, 150), c(150, 120))",
    "drag(1, c(100, 150), c(160, 150))",
    "show('mixed', rgl.scene()$viewpoint$fov, rgl.scene()$viewpoint$theta)",
    # subscenes sharing the mouse move together
    "rgl.close(); open3d(windowRect = c(0, 0, 300, 300), offscreen = FALSE)",
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "cells <- mfrow3d(1, 2, sharedMouse = TRUE)",
    "points3d(rnorm(9), rnorm(9), rnorm(9)); next3d(); points3d(rnorm(9), rnorm(9), rnorm(9))",
    "drag(3, c(225, 150), c(225, 120))",
    "z <- sapply(cells, function(i) par3d('zoom', subscene = i)); show('shared', round(z, 3))",
    # a VTK style keeps its own buttons; a 'user' button is taken from it
    "close3d(); rgl.open(300, 300, offscreen = FALSE, interactor = 'trackball')",
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "points3d(rnorm(50), rnorm(50), rnorm(50)); cam <- function() unlist(rgl.projection()[1:2])",
    "before <- cam()",
    "hits <- 0; rgl.setMouseCallbacks(1, begin = function(x, y) hits <<- hits + 1)",
    "drag(1, c(100, 150), c(180, 150))",
    "show('vtk user', hits, max(abs(cam() - before)) < 1e-12)",
    "drag(3, c(150, 150), c(150, 100))",
    "show('vtk right', max(abs(cam() - before)) > 1e-6)"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  out <- res$output
  expect_match(out, "thesis -36", info = out)
  expect_match(out, "mixed 42 -72", info = out)  # 60 - 18 (rgl's fov); the thesis's turn again
  expect_match(out, "shared 1.822 1.822", info = out)
  expect_match(out, "vtk user 1 TRUE", info = out)
  expect_match(out, "vtk right TRUE", info = out)
})
