test_that("rgl.bg's first colour clears the window", {
  close_all()
  local_device(40, 30)
  expect_invisible(rgl.bg(color = "#336699"))
  expect_all_pixels(snapshot_pixels("bg-colour"), c(0x33, 0x66, 0x99), tol = 0)
  expect_identical(rgl.scene()$background$color, c(0x33, 0x66, 0x99) / 255)
  expect_error(rgl.bg(color = "nocolour"), "'color' contains an unknown colour")
  expect_error(rgl.bg(fogtype = "thick"), "'fogtype' must be one of")
  expect_error(rgl.bg(sphere = NA), "'sphere'")
  expect_identical(rgl.scene()$background$color, c(0x33, 0x66, 0x99) / 255)  # unchanged
})

test_that("the environment sphere shows in color[2], turns with the view, never moves", {
  close_all()
  local_device(80, 80)
  rgl.bg(sphere = TRUE, color = c("black", "red"), back = "fill", lit = FALSE)
  expect_true(rgl.scene()$pipeline$background.sphere)
  rgl.points(0, 0, 0, color = "white", lit = FALSE)
  # All red from inside the filled sphere, but for the one white point.
  expect_gt(share_of_colour(snapshot_pixels("bg-sphere-fill"), c(255, 0, 0), tol = 0),
            1 - 2 / 80^2)
  rgl.bg(sphere = TRUE, color = c("black", "red"), back = "lines", lit = FALSE)
  near <- snapshot_pixels("bg-sphere-lines")
  expect_gt(sum(colour_mask(near, c(255, 0, 0), tol = 0)), 50)   # a wire frame
  expect_gt(sum(colour_mask(near, c(0, 0, 0), tol = 0)), 1000)   # over the clear colour
  # Moving the data far away changes the camera's position, not its turn.
  rgl.clear()
  rgl.points(1e3, 1e3, 1e3, color = "black", lit = FALSE)
  far <- snapshot_pixels("bg-sphere-moved")
  expect_lt(mean(abs(far - near)), 1)
  rgl.viewpoint(theta = 40)
  turned <- snapshot_pixels("bg-sphere-turned")
  expect_gt(mean(abs(turned - near)), 1)
  rgl.bg(sphere = FALSE)
  expect_false(rgl.scene()$pipeline$background.sphere)
  expect_all_pixels(snapshot_pixels("bg-sphere-off"), c(0, 0, 0), tol = 0)
})

fog_scene <- function(fogtype, fog = TRUE) {
  rgl.clear()
  rgl.points(c(0, 0), c(0, 0), c(-1, 1), color = "black", lit = FALSE)  # fixes near and far
  rgl.quads(c(-0.1, 0.1, 0.1, -0.1), c(-0.1, -0.1, 0.1, 0.1), rep(0, 4), color = "white",
            lit = FALSE, fog = fog)
  rgl.bg(color = "black", fogtype = fogtype)
  rgl.viewpoint(phi = 0)
  img <- snapshot_pixels(paste0("fog-", fogtype))
  img[40, 40, 1]
}

test_that("fog follows the SPEC 6 formulas at the fragment's eye distance", {
  close_all()
  local_device(80, 80)
  # Bounds z in [-1, 1], x, y in [-0.1, 0.1]: r, eye at d = 2r, near r, far 3r;
  # the quad at z = 0 lies at eye distance 2r.
  expect_equal(fog_scene("none"), 255)
  expect_equal(fog_scene("linear"), 255 * 0.5, tolerance = 0.02)
  expect_equal(fog_scene("exp"), 255 * exp(-2 / 3), tolerance = 0.02)
  expect_equal(fog_scene("exp2"), 255 * exp(-(2 / 3)^2), tolerance = 0.02)
  expect_equal(fog_scene("linear", fog = FALSE), 255)  # fog = FALSE: not fogged
})

test_that("only fogged scenes carry fog shaders, and only on shapes with fog = TRUE", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  rgl.points(1, 1, 1, fog = FALSE)
  expect_identical(rgl.scene()$pipeline$fogged.shapes, 0)
  rgl.bg(fogtype = "exp")
  expect_identical(rgl.scene()$pipeline$fogged.shapes, 1)
  rgl.points(2, 2, 2)
  expect_identical(rgl.scene()$pipeline$fogged.shapes, 2)
  rgl.bg(fogtype = "none")
  expect_identical(rgl.scene()$pipeline$fogged.shapes, 0)
})

test_that("the contour-edge choice reproduces the thesis's worked example exactly", {
  e <- rglvtk:::rglvtk_bbox_edges(c(0, 0, 0), c(1, 1, 1), c(1.5, 1.2, 3))
  # Faces seen from inside: x lo, y lo, z lo ({1,3,7,5}, {2,1,5,6}, {1,2,4,3}).
  expect_identical(e$faces, c(TRUE, FALSE, TRUE, FALSE, TRUE, FALSE))
  undirected <- function(m) sort(apply(m, 1, function(r) paste(sort(r), collapse = "-")))
  expect_identical(undirected(e$contour),
                   sort(c("2-4", "2-6", "3-4", "3-7", "5-6", "5-7")))
  expect_identical(undirected(e$axes), sort(c("5-6", "5-7", "2-6")))
  expect_identical(paste(sort(e$axes[1, ]), collapse = "-"), "5-6")  # X
  expect_identical(paste(sort(e$axes[2, ]), collapse = "-"), "5-7")  # Y
  expect_identical(paste(sort(e$axes[3, ]), collapse = "-"), "2-6")  # Z
  # From the opposite corner the opposite faces and edges are used.
  e2 <- rglvtk:::rglvtk_bbox_edges(c(0, 0, 0), c(1, 1, 1), c(-0.5, -0.2, -2))
  expect_identical(e2$faces, c(FALSE, TRUE, FALSE, TRUE, FALSE, TRUE))
  # Inside the box every face is seen: no contour, no ticks.
  e3 <- rglvtk:::rglvtk_bbox_edges(c(0, 0, 0), c(1, 1, 1), c(0.5, 0.5, 0.5))
  expect_identical(nrow(e3$contour), 0L)
  expect_true(all(is.na(e3$axes)))
})

test_that("tick rules: at, unit and len, with the hard cases", {
  ticks <- function(..., lo = 0, hi = 10) {
    axis <- list(at = numeric(), lab = character(), unit = 0, len = 5)
    args <- list(...)
    axis[names(args)] <- args
    rglvtk:::rglvtk_bbox_ticks(axis, lo, hi)
  }
  expect_identical(ticks()$at, c(0, 2.5, 5, 7.5, 10))
  expect_identical(ticks(len = 1)$at, 5)
  expect_length(ticks(len = 0)$at, 0)
  expect_identical(ticks(unit = 3)$at, c(0, 3, 6, 9))
  expect_identical(ticks(unit = 3)$labels, c("0", "3", "6", "9"))
  expect_identical(ticks(unit = 4, lo = -9, hi = 9)$at, c(-8, -4, 0, 4, 8))
  at <- ticks(at = c(1, NA, 1, 5, 20, -3), lab = c("one", "na", "again", "five", "x", "y"))
  expect_identical(at$at, c(1, 5))           # NA, duplicates and outside values dropped
  expect_identical(at$labels, c("one", "five"))
  tiny <- ticks(unit = 1e-9)
  expect_true(tiny$capped)                   # millions of ticks refused
  expect_identical(tiny$at, c(0, 2.5, 5, 7.5, 10))
  expect_identical(ticks(lo = 3, hi = 3)$at, 3)  # zero extent: one tick
  expect_identical(ticks(lo = 1e9, hi = 1e9 + 1e-3, len = 2)$labels,
                   c("1000000000", "1000000000.001"))
})

test_that("the bbox follows push and pop, frames the view with its ticks, and pops", {
  close_all()
  local_device(120, 120)
  rgl.points(c(0, 1), c(0, 1), c(0, 1), lit = FALSE)
  plain <- rgl.scene()$camera
  # Unlit: the far faces show their colour exactly.
  rgl.bbox(color = c("#333377", "white"), xunit = 0.25, lit = FALSE)
  s <- rgl.scene()
  expect_identical(s$bbox$ticks, c(5L, 5L, 5L))
  expect_true(all(!is.na(s$bbox$edges)))
  expect_gt(sqrt(sum((s$camera$position - s$camera$focal)^2)),
            sqrt(sum((plain$position - plain$focal)^2)))  # room for the ticks
  img <- snapshot_pixels("bbox")
  expect_gt(sum(colour_mask(img, c(255, 255, 255), tol = 60)), 30)   # ticks and labels
  expect_gt(sum(colour_mask(img, c(0x33, 0x33, 0x77), tol = 40)), 100) # the far faces
  rgl.points(3, 3, 3)
  expect_identical(rgl.scene()$bbox$ticks[1], 13L)  # 0, 0.25, ..., 3
  rgl.pop()
  expect_identical(rgl.scene()$bbox$ticks[1], 5L)
  rgl.pop("bbox")
  expect_null(rgl.scene()$bbox)
  expect_equal(rgl.scene()$camera, plain)
})

test_that("the ticks move to other edges as the view turns", {
  close_all()
  local_device(64, 64)
  rgl.points(c(0, 1), c(0, 1), c(0, 1))
  rgl.bbox()
  rgl.viewpoint(theta = 30, phi = 20)
  a <- rgl.scene()$bbox$edges
  rgl.viewpoint(theta = 210, phi = -20)
  b <- rgl.scene()$bbox$edges
  expect_false(identical(a, b))
})

test_that("bbox hard cases: a tiny unit warns, zero extents stay finite, bad input errors", {
  close_all()
  local_device(64, 64)
  rgl.points(c(0, 10), c(0, 10), c(0, 10))
  expect_warning(rgl.bbox(xunit = 1e-9), "more than 100 ticks")
  expect_identical(rgl.scene()$bbox$ticks[1], 5L)
  rgl.clear()
  rgl.points(5, 5, 5)
  rgl.bbox()
  s <- rgl.scene()
  expect_true(all(is.finite(unlist(s$camera))))
  expect_identical(s$bbox$ticks, c(1L, 1L, 1L))
  img <- snapshot_pixels("bbox-point")
  expect_true(all(is.finite(img)))
  expect_error(rgl.bbox(xat = "a"), "'xat' must be numeric")
  expect_error(rgl.bbox(xat = 1:3, xlab = c("a", "b")), "'xlab' must have one label per value")
  expect_error(rgl.bbox(ylen = -1), "'ylen'")
  expect_error(rgl.bbox(zunit = -2), "'zunit' must be >= 0")
  expect_error(rgl.bbox(marklen = 0), "'marklen' must be greater than 0")
  expect_silent(rgl.bbox(xat = c(5, NA, 5, 99), xlab = c("five", "na", "dup", "out")))
})

test_that("the GPU's fog is the model's fogFactor()", {
  close_all()
  local_device(80, 80)
  # As above: the quad at eye distance 2r, near r, far 3r.
  for (type in c("linear", "exp", "exp2")) {
    code <- match(type, c("none", "linear", "exp", "exp2")) - 1L
    expected <- 255 * rglvtk:::rglvtk_test_fog_factor(code, 2, 1, 3)
    expect_lte(abs(fog_scene(type) - expected), 1.5)
  }
})
