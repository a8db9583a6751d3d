# Spheres stay round under a non-isometric scale (par3d("scale"), aspect3d()), as rgl
# draws them, whether ray-cast (imposters) or drawn as meshes (the quality "mesh", a
# texture, lines, or clip planes in the subscene).

scaled_spheres <- function(spheres, clip = FALSE) {
  id <- open3d(windowRect = c(0, 0, 200, 200), offscreen = TRUE)
  on.exit(close3d(id))
  rgl.quality(spheres = spheres, segments = 64, antialias = "none")
  spheres3d(c(-1, 1), 0, 0, radius = 0.4, color = "orange")
  par3d(scale = c(1, 1, 4))
  par3d(FOV = 0)  # open3d()'s view: z up, seen from the front
  if (clip) clipplanes3d(0, 0, 1, 100)  # cuts nothing, but makes the spheres meshes
  snapshot_pixels(sprintf("scaled-spheres-%s-%s", spheres, clip))
}

blob_extent <- function(img) {
  m <- rowSums(img[, , 1:3], dims = 2) < 3 * 250  # not the white background
  c(width = max(rowSums(m)), height = max(colSums(m)))
}

test_that("mesh and imposter spheres are round under par3d(scale = c(1, 1, 4))", {
  imposter <- scaled_spheres("imposter")
  for (variant in list(list("mesh", FALSE), list("imposter", TRUE))) {
    mesh <- scaled_spheres(variant[[1]], variant[[2]])
    for (img in list(imposter, mesh)) {
      e <- blob_extent(img)
      expect_gt(e[["height"]], 30)
      # Two round spheres side by side, z up: each as high as wide, so the pair's
      # rows hold twice as many pixels as its columns (not stretched 4 times in z).
      expect_lt(abs(e[["width"]] / e[["height"]] - 2), 0.15)
    }
    a <- rowSums(imposter[, , 1:3], dims = 2) < 3 * 250
    b <- rowSums(mesh[, , 1:3], dims = 2) < 3 * 250
    expect_lt(sum(xor(a, b)) / sum(a), 0.05)
  }
})

test_that("spheres' extent is their radius over the scale, and aspect3d() settles it", {
  id <- open3d(windowRect = c(0, 0, 100, 100), offscreen = TRUE)
  on.exit(close3d(id))
  spheres3d(c(0, 1), c(0, 1), c(0, 0.1), radius = 0.1)
  expect_equal(par3d("bbox"), c(-0.1, 1.1, -0.1, 1.1, -0.1, 0.2))
  par3d(scale = c(1, 2, 10))
  expect_equal(par3d("bbox"), c(-0.1, 1.1, -0.05, 1.05, -0.01, 0.11))
  # rgl 1.0.1's answer for the same calls: the fixed point of the scale.
  par3d(scale = c(1, 1, 1))
  aspect3d(1, 1, 1)
  expect_equal(par3d("scale"), c(0.8185443, 0.8185443, 8.1674461), tolerance = 1e-6)
  # Other shapes' extents do not depend on the scale.
  clear3d()
  points3d(c(0, 1), c(0, 1), c(0, 0.1))
  par3d(scale = c(1, 2, 10))
  expect_equal(par3d("bbox"), c(0, 1, 0, 1, 0, 0.1))
})

test_that("a scale that stretches the spheres beyond single precision can be reset", {
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d(id))
  spheres3d(0, 0, 0, radius = 1, color = "orange")
  par3d(scale = c(1e-38, 1, 1))
  # Judged at the scale asked for, not at the one being left.
  par3d(scale = c(1, 1, 1))
  expect_equal(par3d("scale"), c(1, 1, 1))
  expect_equal(par3d("bbox"), c(-1, 1, -1, 1, -1, 1), tolerance = 1e-6)
  # A scale that does overflow is still refused, and leaves the view alone.
  expect_error(par3d(scale = c(1e-300, 1, 1)), "'scale'")
  expect_equal(par3d("scale"), c(1, 1, 1))
})
