# Hard cases: each gives a finite, correct picture or a clear error -- never a
# crash, a hang, an empty frame or NaN in rgl.scene().

expect_finite_scene <- function() {
  s <- rgl.scene()
  nums <- unlist(s[c("viewpoint", "camera", "bounds")])
  nums <- nums[vapply(nums, is.numeric, logical(1))]
  expect_true(all(is.finite(as.numeric(nums))), info = paste(names(nums), collapse = " "))
  invisible(s)
}

white_columns <- function(img) which(colSums(colour_mask(img, c(255, 255, 255), tol = 10)) > 0)
white_rows <- function(img) which(rowSums(colour_mask(img, c(255, 255, 255), tol = 10)) > 0)

test_that("far from the origin (1e9, 1e12, -3e9 with 1e-3 steps) renders like at the origin", {
  close_all()
  local_device(160, 120)
  draw <- function(offset) {
    rgl.clear()
    s <- (0:10) * 1e-3
    rgl.points(offset + s, offset + s * 0.5, offset + 0 * s, color = "white", lit = FALSE)
    rgl.lines(offset + c(0, 0.01), offset + c(0.006, 0.006), offset + c(0, 0), color = "white",
              lit = FALSE)
    rgl.surface(offset + c(0, 0.004), offset + c(0, 0.004), matrix(offset - 0.002, 2, 2),
                color = "white", lit = FALSE)
    expect_finite_scene()
    snapshot_pixels("offset")
  }
  at0 <- draw(0)
  expect_gt(length(white_columns(at0)), 20)
  for (offset in c(1e9, 1e12, -3e9)) {
    img <- draw(offset)
    # Every edge within 1 pixel of where it is at the origin.
    expect_lte(max(abs(range(white_columns(img)) - range(white_columns(at0)))), 1)
    expect_lte(max(abs(range(white_rows(img)) - range(white_rows(at0)))), 1)
    expect_lt(abs(sum(colour_mask(img, c(255, 255, 255), tol = 10)) -
                  sum(colour_mask(at0, c(255, 255, 255), tol = 10))), 0.1 * count_not(at0))
  }
})

test_that("zero extents: one point, identical points, flat surface, axis line, popped scene", {
  close_all()
  local_device(64, 64)
  cases <- list(
    one = function() rgl.points(3, 4, 5, color = "white", size = 3, lit = FALSE),
    same = function() rgl.points(rep(-2, 5), rep(7, 5), rep(1, 5), color = "white", size = 3,
                                 lit = FALSE),
    flat = function() rgl.surface(1:4, 1:3, matrix(2, 4, 3), color = "white", lit = FALSE),
    axis = function() rgl.lines(c(0, 10), c(0, 0), c(0, 0), color = "white", lit = FALSE))
  for (name in names(cases)) {
    rgl.clear()
    cases[[name]]()
    expect_finite_scene()
    expect_gt(count_not(snapshot_pixels(paste0("zero-", name))), 0, label = name)
  }
  rgl.pop()
  expect_finite_scene()
  expect_all_pixels(snapshot_pixels("zero-popped"), c(0, 0, 0), tol = 0)
})

test_that("extents of 1e-15 and 1e15 render like extent 1", {
  close_all()
  local_device(64, 64)
  draw <- function(scale) {
    rgl.clear()
    rgl.triangles(scale * tri_x, scale * tri_y, scale * tri_z, color = "white", lit = FALSE)
    rgl.points(scale * c(-1, 1), scale * c(1, 1), c(0, 0), color = "white", size = 3, lit = FALSE)
    expect_finite_scene()
    snapshot_pixels("scale")
  }
  unit <- draw(1)
  expect_gt(count_not(unit), 300)
  expect_lt(mean(abs(draw(1e-15) - unit)), 1)
  expect_lt(mean(abs(draw(1e15) - unit)), 1)
})

test_that("the camera at phi = +-90 and just inside, fov at both ends, zoom 0 (none) and 0.1", {
  close_all()
  local_device(64, 64)
  rgl.triangles(tri_x, tri_z, tri_y, color = "white", lit = FALSE)  # lying in the x-z plane
  rgl.points(c(-1, 1), c(0.5, 0.5), c(0, 0), color = "white", size = 3, lit = FALSE)
  for (vp in list(list(phi = 90), list(phi = -90), list(phi = 89.999), list(phi = -89.999),
                  list(fov = 0), list(fov = 179), list(fov = 0.001), list(zoom = 0),
                  list(zoom = 0.1))) {
    do.call(rgl.viewpoint, vp)
    expect_finite_scene()
    expect_gt(count_not(snapshot_pixels("camera")), 0, label = deparse(vp))
  }
  rgl.viewpoint(phi = 90)
  top <- snapshot_pixels("top")
  rgl.viewpoint(phi = 89.999)
  expect_lt(mean(abs(snapshot_pixels("near-top") - top)), 1)
})

test_that("NA, NaN, Inf and -Inf drop primitives; all-NA input draws nothing", {
  close_all()
  local_device(64, 64)
  bad <- c(NA, NaN, Inf, -Inf)
  for (b in bad) {
    rgl.clear()
    rgl.triangles(c(tri_x, b, 1, 2), c(tri_y, 0, 0, 1), c(tri_z, 0, 0, 0), color = "white",
                  lit = FALSE)
    s <- expect_finite_scene()
    expect_identical(c(s$shapes$primitives, s$shapes$dropped), c(1, 1))
    rgl.spheres(c(0, 1), c(0, b), c(0, 0), radius = c(0.5, 0.5))
    rgl.spheres(c(0, 1), c(0, 0), c(0, 0), radius = c(0.5, if (identical(b, -Inf)) NA else b))
    y <- matrix(0, 3, 3)
    y[2, 2] <- b
    rgl.surface(1:3, 1:3, y)
    s <- expect_finite_scene()
    expect_identical(s$shapes$dropped, c(1, 1, 1, 4))
    expect_gt(count_not(snapshot_pixels("nonfinite")), 0)
  }
  rgl.clear()
  rgl.points(rep(NA, 10), rep(NA, 10), rep(NA, 10))
  rgl.surface(1:2, 1:2, matrix(NA, 2, 2))
  rgl.spheres(NA, NA, NA)
  s <- expect_finite_scene()
  expect_null(s$bounds)
  expect_identical(s$shapes$primitives, c(0, 0, 0))
  expect_all_pixels(snapshot_pixels("all-na"), c(0, 0, 0), tol = 0)
  expect_error(rgl.spheres(0, 0, 0, radius = -Inf), "'radius' must be >= 0")
  expect_error(rgl.points(0, 0, 0, alpha = NA), "'alpha' must be in \\[0, 1\\], without NA")
  expect_error(rgl.points(0, 0, 0, alpha = Inf), "'alpha'")
})

test_that("degenerate triangles and quads leave no NaN normals and no artefacts", {
  close_all()
  local_device(64, 64)
  rgl.clear("lights")
  rgl.light(specular = "black")
  good_x <- tri_x - 1.5
  rgl.triangles(good_x, tri_y, tri_z, color = "white", specular = "black")
  reference <- snapshot_pixels("good-triangle")
  # Zero-area, repeated-vertex and collinear faces beside it draw nothing visible.
  rgl.triangles(c(1, 1, 1), c(0, 0, 0), c(0, 0, 0), color = "red", specular = "black")
  rgl.triangles(c(1, 1, 2), c(0, 0, 1), c(0, 0, 0), color = "red", specular = "black")
  rgl.triangles(c(1, 1.5, 2), c(-1, -1, -1), c(0, 0, 0), color = "red", specular = "black")
  rgl.quads(c(1, 1, 1, 1), c(1, 1, 1, 1), c(0, 0, 0, 0), color = "red", specular = "black")
  rgl.quads(c(1, 2, 2, 1), c(0, 0, 0, 0), c(0, 0, 0, 0), color = "red", specular = "black")
  rgl.points(c(-1.5, 2), c(1, 1), c(0, 0), color = "black", lit = FALSE)  # same bounds
  expect_finite_scene()
  img <- snapshot_pixels("degenerate")
  expect_true(all(is.finite(img)))
  left <- 1:28
  expect_lt(mean(abs(img[, left, ] - snapshot_pixels("good-only")[, left, ])), 2)
  expect_lt(sum(img[, , 1] > 200 & img[, , 2] < 50), 6)  # no red faces appear
})

test_that("a 2 x 2 surface, radius 0 and huge radii", {
  close_all()
  local_device(64, 64)
  rgl.surface(c(0, 1), c(0, 1), matrix(c(0, 1, 1, 0), 2, 2), color = "white", lit = FALSE)
  expect_finite_scene()
  expect_gt(count_not(snapshot_pixels("surface-2x2")), 100)
  rgl.clear()
  rgl.spheres(0, 0, 0, radius = 0)
  rgl.points(1, 1, 1, color = "white", lit = FALSE)
  expect_finite_scene()
  rgl.clear()
  rgl.spheres(0, 0, 0, radius = 1, color = "white", lit = FALSE)
  unit <- snapshot_pixels("unit-sphere")
  rgl.clear()
  rgl.spheres(0, 0, 0, radius = 1e12, color = "white", lit = FALSE)
  s <- expect_finite_scene()
  expect_identical(s$bounds, rep(c(-1e12, 1e12), 3))
  huge <- snapshot_pixels("huge-sphere")
  expect_gt(count_not(huge), 500)
  expect_lt(mean(abs(huge - unit)), 1)
})

test_that("bbox ticks: tiny unit capped with a warning, len 0 and 1, NA and duplicates", {
  close_all()
  local_device(96, 96)
  rgl.points(c(0, 1), c(0, 1), c(0, 0), color = "white", lit = FALSE)  # zero z extent
  expect_warning(rgl.bbox(xunit = 1e-12, ylen = 0, zlen = 1), "more than 100 ticks")
  s <- expect_finite_scene()
  expect_identical(s$bbox$ticks, c(5L, 0L, 1L))
  rgl.bbox(xat = c(0.5, NA, 0.5, 7))
  expect_identical(rgl.scene()$bbox$ticks[1], 1L)
  expect_true(all(is.finite(snapshot_pixels("bbox-hard"))))
})

test_that("lengths that would overflow 32-bit counts are refused before anything is allocated", {
  close_all()
  local_device()
  huge <- seq_len(2^31)  # a compact sequence: no memory behind it
  before <- gc()[2, 2]
  expect_error(rgl.points(huge, huge, huge), "more than 2\\^31 - 1 vertices")
  expect_lt(gc()[2, 2] - before, 100)  # Mb: nothing was copied
  expect_identical(nrow(rgl.scene()$shapes), 0L)
})
