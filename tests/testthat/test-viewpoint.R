test_that("the camera follows the SPEC 4 formulas", {
  close_all()
  local_device(100, 100)
  rgl.points(c(0, 2), c(0, 2), c(0, 2))
  r <- sqrt(12) / 2
  centre <- c(1, 1, 1)
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  cam <- rgl.scene()$camera
  d <- r / sin(pi / 6)
  expect_equal(cam$focal, centre)
  expect_equal(cam$position, centre + c(0, 0, d))
  expect_equal(cam$up, c(0, 1, 0))
  expect_equal(cam$near, d - r)
  expect_equal(cam$far, d - r + 2 * r)
  expect_equal(cam$angle, 60)
  expect_false(cam$orthographic)

  rgl.viewpoint(theta = 90, phi = 0, fov = 90)
  cam <- rgl.scene()$camera
  d <- r / sin(pi / 4)
  expect_equal(cam$position, centre + c(d, 0, 0))

  rgl.viewpoint(theta = 0, phi = 90, fov = 60)
  cam <- rgl.scene()$camera
  expect_equal(cam$position, centre + c(0, 2 * r, 0))
  expect_equal(cam$up, c(0, 0, -1))  # well defined at the pole

  # SPEC 4: zoom is a factor on the frustum's extent (0.5 magnifies twice).
  rgl.viewpoint(theta = 30, phi = 20, fov = 60, zoom = 0.5)
  cam <- rgl.scene()$camera
  expect_equal(cam$angle, 2 * atan(tan(pi / 6) / 2) * 180 / pi)
  e <- c(sin(30 * pi / 180) * cos(20 * pi / 180), sin(20 * pi / 180),
         cos(30 * pi / 180) * cos(20 * pi / 180))
  expect_equal(cam$position, centre + 2 * r * e)

  rgl.viewpoint(fov = 0, zoom = 0.1)
  cam <- rgl.scene()$camera
  expect_true(cam$orthographic)
  expect_equal(cam$scale, r / 10)
})

test_that("out-of-range values are clamped with a warning; bad ones are errors", {
  close_all()
  local_device()
  expect_warning(rgl.viewpoint(phi = 100), "'phi' = 100 is outside \\[-90, 90\\]; using 90")
  expect_identical(rgl.scene()$viewpoint$phi, 90)
  expect_warning(rgl.viewpoint(fov = 200), "'fov'")
  expect_identical(rgl.scene()$viewpoint$fov, 179)
  # A negative zoom is taken as 0, the thesis's default, which means no zoom (SPEC 4).
  expect_warning(rgl.viewpoint(zoom = -1), "'zoom'")
  expect_identical(rgl.scene()$viewpoint$zoom, 1)
  expect_identical(rgl.scene()$viewpoint$zoom, par3d("zoom"))
  # A factor above 1 shrinks the view; no longer clamped to [0, 1].
  expect_silent(rgl.viewpoint(zoom = 3))
  expect_identical(rgl.scene()$viewpoint$zoom, 3)
  expect_identical(par3d("zoom"), 3)
  before <- rgl.scene()
  expect_error(rgl.viewpoint(theta = NA), "'theta' must be a single finite number")
  expect_error(rgl.viewpoint(fov = Inf), "'fov'")
  expect_error(rgl.viewpoint(interactive = "no"), "'interactive'")
  expect_identical(rgl.scene(), before)
  expect_silent(rgl.viewpoint(theta = 720))  # any theta
})

test_that("empty and one-point scenes frame sensibly", {
  close_all()
  local_device(64, 64)
  cam <- rgl.scene()$camera
  expect_equal(cam$focal, c(0, 0, 0))
  expect_equal(sqrt(sum(cam$position^2)), 2)  # unit sphere, fov 60: d = 2
  rgl.points(5, 5, 5, color = "white", size = 3, lit = FALSE)
  cam <- rgl.scene()$camera
  expect_equal(cam$focal, c(5, 5, 5))
  expect_true(all(is.finite(unlist(cam))))
  img <- snapshot_pixels("one-point")
  ctr <- centre_of(img, c(255, 255, 255))
  expect_equal(unname(ctr), c(32.5, 32.5), tolerance = 0.05)
})

test_that("phi = 90 and 89.9 give nearly the same non-empty picture", {
  close_all()
  local_device(64, 64)
  rgl.triangles(c(-1, 1, 0), c(0, 0, 0), c(1, 1, -1), color = c("red", "green", "blue"),
                lit = FALSE)
  rgl.points(c(-1, 1), c(0.5, 0.5), c(-1, -1), color = "white", size = 3, lit = FALSE)
  rgl.viewpoint(phi = 90)
  top <- snapshot_pixels("phi90")
  rgl.viewpoint(phi = 89.9)
  near_top <- snapshot_pixels("phi89.9")
  expect_gt(count_not(top), 300)
  expect_lt(mean(abs(top - near_top)), 2)
  rgl.viewpoint(phi = -90)
  expect_gt(count_not(snapshot_pixels("phi-90")), 300)
})

test_that("fov = 0 keeps a far object as large as a near one", {
  close_all()
  local_device(128, 64)
  quad <- function(x0, z, colour) {
    rgl.quads(x0 + c(-0.5, 0.5, 0.5, -0.5), c(-0.5, -0.5, 0.5, 0.5), rep(z, 4), color = colour,
              lit = FALSE)
  }
  quad(-1, 1, "red")    # near
  quad(1, -3, "green")  # far
  width <- function(img, rgb) sum(colSums(colour_mask(img, rgb)) > 0)
  rgl.viewpoint(phi = 0, fov = 60)
  persp <- snapshot_pixels("persp")
  expect_gt(width(persp, c(255, 0, 0)), width(persp, c(0, 255, 0)) + 3)
  rgl.viewpoint(phi = 0, fov = 0)
  ortho <- snapshot_pixels("ortho")
  expect_gt(width(ortho, c(0, 255, 0)), 5)
  expect_lte(abs(width(ortho, c(255, 0, 0)) - width(ortho, c(0, 255, 0))), 1)
})

test_that("zoom 0.5 doubles an object's width; 0 is no zoom", {
  close_all()
  local_device(128, 128)
  rgl.points(c(-2, 2), c(-2, 2), c(0, 0), color = "black", lit = FALSE)  # fixes the frame
  rgl.quads(c(-0.3, 0.3, 0.3, -0.3), c(-0.3, -0.3, 0.3, 0.3), rep(0, 4), color = "white",
            lit = FALSE)
  width <- function() {
    sum(colSums(colour_mask(snapshot_pixels("zoom"), c(255, 255, 255))) > 0)
  }
  rgl.viewpoint(phi = 0, zoom = 0)
  w0 <- width()
  rgl.viewpoint(phi = 0, zoom = 0.5)
  w1 <- width()
  rgl.viewpoint(phi = 0, zoom = 1)
  expect_identical(width(), w0)
  expect_gt(w0, 5)
  expect_equal(w1 / w0, 2, tolerance = 0.12)
})

test_that("a light at theta = 90 lights a sphere's right half", {
  close_all()
  local_device(64, 64)
  s <- sphere_quads()
  rgl.clear("lights")
  rgl.light(theta = 90, specular = "black")
  rgl.quads(s$x, s$y, s$z, color = "white", specular = "black")
  rgl.viewpoint(phi = 0)
  b <- half_brightness(snapshot_pixels("light-right"))
  expect_gt(b[["right"]], 0.2)
  expect_lt(b[["left"]], 0.02)
})

test_that("a scene light stays put when the camera turns; a viewpoint.rel light follows", {
  close_all()
  local_device(64, 64)
  s <- sphere_quads()
  rgl.quads(s$x, s$y, s$z, color = "white", specular = "black")
  rgl.clear("lights")
  rgl.light(theta = 90, viewpoint.rel = FALSE, specular = "black")  # from +x, in the scene
  rgl.viewpoint(theta = 90, phi = 0)                      # now looking from +x
  fixed <- snapshot_pixels("scene-light")
  expect_gt(fixed[32, 32, 1], 200)                         # the lit side faces us
  b <- half_brightness(fixed)
  expect_lt(abs(b[["left"]] - b[["right"]]), 0.05)

  rgl.clear("lights")
  rgl.light(theta = 90, viewpoint.rel = TRUE, specular = "black")  # from the viewer's right
  follows <- half_brightness(snapshot_pixels("camera-light"))
  expect_gt(follows[["right"]], 0.2)
  expect_lt(follows[["left"]], 0.02)
})

test_that("mouse drags in a window change the viewpoint while R keeps answering", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(
    "rgl.open(300, 300, offscreen = FALSE)",
    "rgl.viewpoint()",  # from fov 60, not the new device's 90
    "rgl.points(rnorm(50), rnorm(50), rnorm(50), lit = FALSE)",
    xdotool_drag_code(),
    "wait <- function() { n <- 0; for (i in 1:30) { Sys.sleep(0.05); n <- n + (rgl.cur() == 1) }; n }",
    "drag(1, c(100, 150), c(160, 150)); answered <- wait()",
    "v <- rgl.scene()$viewpoint",
    "cat('left', v$theta, v$phi, 'answered', answered, '\\n')",
    "drag(2, c(150, 150), c(150, 120)); invisible(wait())",
    "cat('middle', rgl.scene()$viewpoint$fov, '\\n')",
    "drag(3, c(150, 150), c(150, 120)); invisible(wait())",
    "cat('right', rgl.scene()$viewpoint$zoom, '\\n')",
    "rgl.viewpoint(interactive = FALSE)",
    "drag(1, c(100, 150), c(200, 150)); invisible(wait())",
    "cat('fixed', rgl.scene()$viewpoint$theta, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  # 60 pixels of 300 across: 36 degrees; dragging right turns theta down.
  expect_match(res$output, "left -36 15 answered 30")
  # Dragging up by 30 of 300 pixels widens the view by 18 degrees and magnifies by
  # e^(30 * 0.02), rgl's zoom step (SPEC 4: the same factor as par3d("zoom")).
  expect_match(res$output, "middle 78")
  expect_match(res$output, "right 0.5488")
  expect_match(res$output, "fixed 0")
})
