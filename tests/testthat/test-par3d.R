# par3d()'s device parameters (issue 17, items 1, 5 and 6): resizing an open device
# (windowRect, snapshot3d(width, height)), ignoreExtent, skipRedraw, settable
# viewports, observer3d(), and the matrices and window coordinates against the numbers
# rgl 1.0.1 gives for the same scenes (computed with rgl in a separate process under
# xvfb-run, tools/par3d-rgl-numbers.R, and written down here: the tests never need rgl).

local_device3d <- function(width = 256, height = 256, offscreen = TRUE, env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, width, height), offscreen = offscreen)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

snapshot_array <- function(...) {
  f <- tempfile(fileext = ".png")
  snapshot3d(f, ...)
  png::readPNG(f) * 255
}

# A red square over the whole of a 2 x 2 data square seen straight on, orthographic:
# it fills the middle of the window, whatever its size.
red_square <- function() {
  view3d(userMatrix = diag(4), fov = 0)
  quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = "red", lit = FALSE)
}

# rgl 1.0.1's numbers for points3d(c(0, 1, 2), c(0, 2, 1), c(0, 1, 3)) after open3d()
# and par3d(windowRect = c(0, 0, 256, 256)), and after the steps of each test.
rgl_points <- list(c(0, 1, 2), c(0, 2, 1), c(0, 1, 3))
rgl_model <- matrix(c(1, 0, 0, 0, 0, 0.342020153999329, -0.939692616462708, 0,
                      0, 0.939692616462708, 0.342020153999329, 0,
                      -1, -1.75155913829803, -7.53856563568115, 1), 4, 4)
rgl_proj <- matrix(c(3.73205089569092, 0, 0, 0, 0, 3.73205089569092, 0, 0,
                     0, 0, -3.86370277404785, -1, 0, 0, -28.7137222290039, 0), 4, 4)
rgl_observer <- c(0, 0, 7.96522808074951)
rgl_u2w <- matrix(c(0.252469430124309, 0.5, 0.750399345319702,
                    0.0664355683261126, 0.473718731949213, 0.852947609021066,
                    0.527396108880721, 0.849990356353503, 0.505324271293558), 3, 3)
# rgl computes in single precision.
tol <- 1e-6

test_that("modelMatrix, projMatrix, observer and rgl.user2window() are rgl's numbers", {
  local_device3d()
  do.call(points3d, rgl_points)
  expect_equal(par3d("modelMatrix"), rgl_model, tolerance = tol)
  expect_equal(par3d("projMatrix"), rgl_proj, tolerance = tol)
  expect_equal(par3d("observer"), rgl_observer, tolerance = tol)
  expect_equal(unname(par3d("viewport")), c(0L, 0L, 256L, 256L))
  expect_equal(do.call(rgl.user2window, rgl_points), rgl_u2w, tolerance = tol)
  expect_equal(rgl.window2user(rgl_u2w), do.call(cbind, rgl_points), tolerance = 1e-6)
  # view3d() with rgl's numbers, in a 300 x 200 window.
  par3d(windowRect = c(0, 0, 300, 200))
  # Only the aspect changed: rgl's projection for the 300 x 200 window.
  expect_equal(par3d("projMatrix")[1, 1], 2.48803377151489, tolerance = tol)
  expect_equal(par3d("projMatrix")[-1, ], rgl_proj[-1, ], tolerance = tol)
  expect_equal(par3d("modelMatrix"), rgl_model, tolerance = tol)
  view3d(theta = 30, phi = 20, fov = 45, zoom = 0.7)
  expect_equal(par3d("modelMatrix"), matrix(c(
    0.866025388240814, -0.171010062098503, 0.469846308231354, 0,
    0, 0.939692616462708, 0.342020124197006, 0,
    -0.5, -0.296198099851608, 0.813797652721405, 0,
    -0.116025388240814, -0.324385404586792, -7.41965961456299, 1), 4, 4), tolerance = tol)
  expect_equal(par3d("projMatrix"), matrix(c(
    2.29925084114075, 0, 0, 0, 0, 3.44887661933899, 0, 0,
    0, 0, -2.61312627792358, -1, 0, 0, -12.0156106948853, 0), 4, 4), tolerance = tol)
  expect_equal(par3d("observer"), c(0, 0, 5.38709688186646), tolerance = tol)
})

test_that("par3d(windowRect = ) resizes an offscreen device, and its viewport follows", {
  local_device3d(128, 128)
  red_square()
  old <- par3d(windowRect = c(0, 0, 300, 200))
  expect_equal(old$windowRect, c(0L, 0L, 128L, 128L))
  expect_equal(par3d("windowRect"), c(0L, 0L, 300L, 200L))
  expect_equal(unname(par3d("viewport")), c(0L, 0L, 300L, 200L))
  expect_equal(rgl.scene()$device[c("width", "height")], list(width = 300L, height = 200L))
  img <- snapshot_array()
  expect_equal(dim(img), c(200L, 300L, 3L))
  red <- colour_mask(img, c(255, 0, 0), tol = 3)
  expect_true(red[100, 150])
  expect_false(red[100, 5])
  # The square is centred in the new window.
  cols <- which(colSums(red) > 0)
  rows <- which(rowSums(red) > 0)
  expect_equal(mean(range(cols)), 150.5, tolerance = 0.02)
  expect_equal(mean(range(rows)), 100.5, tolerance = 0.02)
  # Back, and the position is kept.
  par3d(windowRect = c(20, 30, 84, 94))
  expect_equal(par3d("windowRect"), c(20L, 30L, 84L, 94L))
  expect_equal(dim(snapshot_array()), c(64L, 64L, 3L))
})

test_that("subscene viewports follow a resize as fractions, as rgl's do", {
  local_device3d(300, 200)
  root <- currentSubscene3d()
  # The subscene copies its parent's viewpoint (as rgl's script, whose root had this).
  view3d(theta = 30, phi = 20, fov = 45, zoom = 0.7)
  s <- newSubscene3d("replace", "replace", "replace", newviewport = c(128, 0, 128, 128))
  useSubscene3d(s)
  expect_equal(unname(par3d("viewport")), c(128L, 0L, 128L, 128L))
  # rgl 1.0.1: c(171, 0, 171, 256) and the root's whole window.
  par3d(windowRect = c(0, 0, 400, 400))
  expect_equal(unname(par3d("viewport", subscene = s)), c(171L, 0L, 171L, 256L))
  expect_equal(unname(par3d("viewport", subscene = root)), c(0L, 0L, 400L, 400L))
  # A subscene's viewport is settable in pixels; rgl.user2window() adds its offset
  # in viewport units, as rgl: rgl 1.0.1 gives c(0.6, 0.9, 0.6913417).
  par3d(viewport = c(10, 20, 100, 50), subscene = s)
  expect_equal(unname(par3d("viewport", subscene = s)), c(10L, 20L, 100L, 50L))
  points3d(1:3, 1:3, 1:3)
  expect_equal(as.vector(rgl.user2window(2, 2, 2)), c(0.6, 0.9, 0.6913417), tolerance = 1e-6)
  expect_equal(as.vector(rgl.window2user(0.6, 0.9, 0.6913417)), c(2, 2, 2), tolerance = 1e-5)
  # snapshot3d() at another size, as rgl: the picture has it, the window gets its
  # size back (rgl 1.0.1: 100 x 150 pixels, windowRect c(0, 0, 400, 400) after).
  img <- snapshot_array(width = 150, height = 100)
  expect_equal(dim(img), c(100L, 150L, 3L))
  expect_equal(par3d("windowRect"), c(0L, 0L, 400L, 400L))
  expect_equal(unname(par3d("viewport", subscene = s)), c(10L, 20L, 100L, 50L))
})

test_that("snapshot3d(width, height) renders at that size and restores the window", {
  local_device3d(120, 80)
  red_square()
  img <- snapshot_array(width = 240)
  expect_equal(dim(img), c(80L, 240L, 3L))
  red <- colour_mask(img, c(255, 0, 0), tol = 3)
  expect_equal(mean(range(which(colSums(red) > 0))), 120.5, tolerance = 0.02)
  expect_equal(par3d("windowRect"), c(0L, 0L, 120L, 80L))
  expect_equal(dim(snapshot_array(height = 90)), c(90L, 120L, 3L))
  expect_equal(dim(snapshot_array()), c(80L, 120L, 3L))
  # The window's size comes back when the snapshot fails.
  bad <- file.path(tempfile(), "no-such-dir", "x.png")
  expect_error(snapshot3d(bad, width = 200, height = 50))
  expect_equal(par3d("windowRect"), c(0L, 0L, 120L, 80L))
})

test_that("sizes that cannot be had are errors naming the argument, the scene unchanged", {
  local_device3d(64, 64)
  points3d(1, 2, 3)
  before <- rgl.scene()
  expect_error(par3d(windowRect = c(0, 0, 0, 10)), "'windowRect'")
  expect_error(par3d(windowRect = c(0, 0, 9000, 10)), "'windowRect'")
  expect_error(par3d(windowRect = "big"), "'windowRect'")
  expect_error(snapshot3d(tempfile(fileext = ".png"), width = 0), "'width'")
  expect_error(snapshot3d(tempfile(fileext = ".png"), height = 9000), "'height'")
  # Checked before anything is set: the FOV stays.
  expect_error(par3d(FOV = 10, windowRect = c(0, 0, -5, 10)), "'windowRect'")
  expect_equal(rgl.scene(), before)
})

test_that("a window the memory cannot hold is a clear error naming 'windowRect'", {
  # Under a 1 GB address-space limit, a 8000 x 8000 window (about 2 GB) does not fit.
  skip_if(grepl("asan", Sys.getenv("LD_PRELOAD")), "AddressSanitizer cannot run under ulimit -v")
  script <- tempfile(fileext = ".R")
  writeLines(c("library(rglvtk)", "options(rglvtk.display = 'private')",
               "open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)",
               "points3d(1:3, 1:3, 1:3)",
               "r <- tryCatch(par3d(windowRect = c(0, 0, 8000, 8000)), error = function(e) conditionMessage(e))",
               "cat('RESIZE:', r, '\\n')",
               "cat('SIZE:', par3d('windowRect'), '\\n')",
               "cat('DIM:', dim(png::readPNG(snapshot3d())), '\\n')"), script)
  out <- tempfile()
  cmd <- sprintf("ulimit -v %d; exec %s --vanilla %s", 1500000L,
                 shQuote(file.path(R.home("bin"), "Rscript")), shQuote(script))
  status <- suppressWarnings(system2("bash", c("-c", shQuote(cmd)), stdout = out, stderr = out,
                                     timeout = 120))
  output <- paste(readLines(out, warn = FALSE), collapse = "\n")
  expect_equal(status, 0, info = output)
  expect_match(output, paste0("RESIZE: a 8000 x 8000 window \\('windowRect'\\) need about ",
                              "[0-9.]+ GB of memory, but only [0-9.]+ [MG]B are available"))
  expect_match(output, "SIZE: 0 0 64 64")
  expect_match(output, "DIM: 64 64 3")
  expect_no_match(output, "bad_alloc")
})

test_that("ignoreExtent leaves the shapes added under it out of par3d('bbox'), as rgl", {
  local_device3d()
  do.call(points3d, rgl_points)
  expect_equal(par3d("bbox"), c(0, 2, 0, 2, 0, 3))
  expect_false(par3d("ignoreExtent"))
  old <- par3d(ignoreExtent = TRUE)
  expect_false(old$ignoreExtent)
  far <- points3d(10, 10, 10)
  par3d(ignoreExtent = FALSE)
  # rgl 1.0.1: still c(0, 2, 0, 2, 0, 3), and the camera frames the old box.
  expect_equal(par3d("bbox"), c(0, 2, 0, 2, 0, 3))
  expect_equal(par3d("modelMatrix"), rgl_model, tolerance = tol)
  expect_equal(nrow(ids3d()), 2L)
  points3d(4, 4, 4)
  expect_equal(par3d("bbox"), c(0, 4, 0, 4, 0, 4))
  # The flag stays with the shape when it is added to another subscene.
  s <- newSubscene3d(copyShapes = FALSE)
  addToSubscene3d(far, subscene = s)
  expect_equal(par3d("bbox", subscene = s), rep(c(Inf, -Inf), 3))
  pop3d(id = far)
  useSubscene3d(rootSubscene())
  expect_equal(par3d("bbox"), c(0, 4, 0, 4, 0, 4))
})

test_that("read-only parameters warn as rgl and the others are set", {
  local_device3d()
  expect_warning(par3d(bbox = c(0, 10, 0, 10, 0, 10), FOV = 20), 'parameter "bbox" cannot be set')
  expect_equal(par3d("FOV"), 20)
  expect_equal(par3d("bbox"), rep(c(Inf, -Inf), 3))
  expect_warning(par3d(observer = c(1, 1, 1)), 'parameter "observer" cannot be set')
})

test_that("a shown window resizes, and skipRedraw stops it drawing until it is FALSE", {
  user <- local_user_display()
  res <- run_r(c(
    "open3d(windowRect = c(0, 0, 100, 100), offscreen = FALSE)",
    "cat('SHOWN:', !rgl.scene()$device$offscreen, '\\n')",
    "view3d(userMatrix = diag(4), fov = 0)",
    "quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = 'red', lit = FALSE)",
    "par3d(windowRect = c(0, 0, 220, 140))",
    "cat('RECT:', par3d('windowRect'), '\\n')",
    "img <- png::readPNG(snapshot3d()) * 255",
    "cat('DIM:', dim(img), '\\n')",
    "cat('MIDDLE:', img[70, 110, ], '\\n')",
    "renders <- function() rglvtk:::rglvtk_device_flags(NA, NA)$renders",
    "n0 <- renders(); points3d(0, 0, 0); cat('DRAWN:', renders() - n0, '\\n')",
    "par3d(skipRedraw = TRUE); n1 <- renders()",
    "spheres3d(1:5, 0, 0, radius = 0.3, color = 'blue'); bg3d('yellow')",
    "cat('SKIPPED:', renders() - n1, par3d('skipRedraw'), '\\n')",
    "par3d(skipRedraw = FALSE); cat('AFTER:', renders() - n1, '\\n')",
    "par3d(skipRedraw = TRUE); bg3d('green')",
    "img <- png::readPNG(snapshot3d()) * 255",
    "cat('CORNER:', img[2, 2, ], '\\n')",
    "par3d(skipRedraw = FALSE, windowRect = c(30, 40, 250, 180))",
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "for (i in 1:10) Sys.sleep(0.05)",
    "cat(system(sprintf('xdotool getwindowgeometry %s', win), intern = TRUE), sep = '\\n')",
    "cat('MOVED:', par3d('windowRect'), '\\n')"),
    env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "SHOWN: TRUE")
  expect_match(res$output, "RECT: 0 0 220 140")
  expect_match(res$output, "DIM: 140 220 3")
  expect_match(res$output, "MIDDLE: 255 0 0")
  expect_match(res$output, "DRAWN: 1")
  expect_match(res$output, "SKIPPED: 0 TRUE")
  expect_match(res$output, "AFTER: 1")
  # A snapshot renders the current scene whatever skipRedraw says.
  expect_match(res$output, "CORNER: 0 255 0")
  # Moved there too (no window manager on the test server to say otherwise).
  expect_match(res$output, "Position: 30,40")
  expect_match(res$output, "Geometry: 220x140")
  expect_match(res$output, "MOVED: 30 40 250 180")
})

test_that("observer3d() moves the camera as rgl's, and auto = TRUE puts it back", {
  local_device3d(300, 200)
  do.call(points3d, rgl_points)
  prev <- observer3d(0.5, 0.2, 8)
  expect_equal(prev, rgl_observer, tolerance = tol)
  expect_equal(par3d("observer"), c(0.5, 0.2, 8))
  # rgl 1.0.1's matrices for this observer.
  expect_equal(par3d("modelMatrix"), matrix(c(
    1, 0, 0, 0, 0, 0.342020153999329, -0.939692616462708, 0,
    0, 0.939692616462708, 0.342020153999329, 0,
    -1.5, -1.95155918598175, -7.57333755493164, 1), 4, 4), tolerance = tol)
  expect_equal(par3d("projMatrix"), matrix(c(
    2.48803377151489, 0, 0, 0, 0, 3.73205065727234, 0, 0,
    0.209485232830048, 0.125691160559654, -3.88056969642639, -1,
    0, 0, -28.983003616333, 0), 4, 4), tolerance = tol)
  # VTK's camera draws with the same matrices.
  vtk <- rglvtk:::rglvtk_test_vtk_camera()
  p <- rgl.projection()
  expect_equal(vtk$proj %*% vtk$model %*% c(1, 1, 1, 1), p$proj %*% p$model %*% c(1, 1, 1, 1),
               tolerance = 1e-6)
  expect_equal(observer3d(auto = TRUE), c(0.5, 0.2, 8))
  expect_equal(par3d("observer"), rgl_observer, tolerance = tol)
  # No coordinates, auto = FALSE: it stays where it is and stops following the data.
  observer3d()
  points3d(5, 5, 5)
  expect_equal(par3d("observer"), rgl_observer, tolerance = tol)
  observer3d(auto = TRUE)
  # The box is now c(0, 5) a side: rgl's distance for its bounding sphere.
  expect_equal(par3d("observer"), c(0, 0, sqrt(3 * 2.5^2) / sin(15 * pi / 180)), tolerance = tol)
  expect_error(observer3d(1:2, 1:2, 1:2), "'x'")
  expect_error(observer3d(0, 0, Inf), "'x'")
  expect_error(observer3d(auto = NA), "'auto'")
})

test_that("an observer moved sideways moves the picture the other way", {
  local_device3d(128, 128)
  red_square()
  centre <- function(img) {
    red <- colour_mask(img, c(255, 0, 0), tol = 3)
    c(mean(range(which(colSums(red) > 0))), mean(range(which(rowSums(red) > 0))))
  }
  view3d(userMatrix = diag(4), fov = 30)
  base <- centre(snapshot_array())
  expect_equal(base, c(64.5, 64.5), tolerance = 0.02)
  d <- par3d("observer")[3]
  observer3d(0.1, 0, d)
  moved <- centre(snapshot_array())
  expect_lt(moved[1], base[1] - 5)
  expect_gt(moved[1], 30)
  expect_equal(moved[2], base[2], tolerance = 0.02)
  # Where rgl.user2window() says the data's centre is.
  w <- rgl.user2window(0, 0, 0)
  expect_equal(w[1] * 128 + 0.5, moved[1], tolerance = 0.02)
})

test_that("userProjection changes the projection as rgl's does (its row-vector convention)", {
  local_device3d()
  do.call(points3d, rgl_points)
  expect_equal(par3d("userProjection"), diag(4))
  up <- diag(4)
  up[1, 1] <- 0.5
  up[1, 4] <- 0.25
  up[2, 4] <- -0.1
  par3d(userProjection = up)
  expect_equal(par3d("userProjection"), up)
  # rgl 1.0.1's numbers: projMatrix is t(up) %*% the frustum's matrix.
  expect_equal(par3d("projMatrix"), matrix(c(
    1.86602544784546, 0, 0, 0.933012723922729, 0, 3.73205089569092, 0, -0.373205095529556,
    0, 0, -3.86370277404785, -1, 0, 0, -28.7137222290039, 0), 4, 4), tolerance = tol)
  expect_equal(do.call(rgl.user2window, rgl_points), matrix(c(
    0.371472461658033, 0.5, 0.618716544395208, 0.0497528313883552, 0.473856150653917,
    0.834671166508318, 0.528450259185004, 0.848160337294458, 0.50504856822678), 3, 3),
    tolerance = tol)
  # VTK draws with it.
  vtk <- rglvtk:::rglvtk_test_vtk_camera()
  expect_equal(vtk$proj, par3d("projMatrix"), tolerance = 1e-9)
  expect_error(par3d(userProjection = diag(3)), "'userProjection'")
  par3d(userProjection = diag(4))
  expect_equal(par3d("projMatrix"), rgl_proj, tolerance = tol)
})

test_that("listeners are the subscene itself by default and can be set", {
  local_device3d()
  root <- currentSubscene3d()
  expect_equal(par3d("listeners"), root)
  s <- newSubscene3d()
  par3d(listeners = c(root, s))
  expect_equal(par3d("listeners"), c(root, s))
  expect_error(par3d(listeners = 999), "'listeners'")
})

test_that("clear3d('viewpoint') makes the observer automatic and drops the user projection", {
  local_device3d()
  do.call(points3d, rgl_points)
  observer3d(1, 1, 10)
  par3d(userProjection = diag(c(0.5, 0.5, 1, 1)))
  clear3d("viewpoint")
  expect_equal(par3d("userProjection"), diag(4))
  expect_equal(par3d("observer"), rgl_observer, tolerance = tol)
  expect_equal(par3d("projMatrix"), rgl_proj, tolerance = tol)
})
