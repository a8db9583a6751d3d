# Spheres, surfaces, texts and textures, tested on pictures.

test_that("a sphere's silhouette is round with the right pixel radius", {
  close_all()
  local_device(101, 101)
  rgl.spheres(0, 0, 0, radius = 1, color = "white", lit = FALSE)
  rgl.viewpoint(fov = 0)  # orthographic: half the height spans the bounding sphere
  img <- snapshot_pixels("sphere")
  mask <- colour_mask(img, c(255, 255, 255), tol = 10)
  expected_radius <- 101 / 2 / sqrt(3)  # bounds [-1, 1]^3: radius sqrt(3)
  expect_equal(sum(mask), pi * expected_radius^2, tolerance = 0.03)
  widths <- c(sum(colSums(mask) > 0), sum(rowSums(mask) > 0))
  expect_equal(widths, rep(2 * expected_radius, 2), tolerance = 0.04)
  expect_equal(unname(centre_of(img, c(255, 255, 255), tol = 10)), c(51, 51), tolerance = 0.01)
})

test_that("per-sphere radii and colours: radius 2 covers 4 times the area of radius 1", {
  close_all()
  local_device(200, 100)
  rgl.spheres(c(-3, 3), c(0, 0), c(0, 0), radius = c(1, 2), color = c("red", "green"),
              lit = FALSE)
  expect_identical(rgl.scene()$bounds, c(-4, 5, -2, 2, -2, 2))  # radii included
  rgl.viewpoint(fov = 0)
  img <- snapshot_pixels("two-spheres")
  red <- sum(colour_mask(img, c(255, 0, 0), tol = 10))
  green <- sum(colour_mask(img, c(0, 255, 0), tol = 10))
  expect_gt(red, 100)
  expect_equal(green / red, 4, tolerance = 0.06)
})

test_that("spheres with non-finite centres or radii are dropped; negative radii are errors", {
  close_all()
  local_device()
  rgl.spheres(c(0, NA, 2, 3), c(0, 0, Inf, 0), c(0, 0, 0, 0), radius = c(1, 1, 1, NaN))
  s <- rgl.scene()$shapes
  expect_identical(c(s$primitives, s$dropped), c(1, 3))
  before <- rgl.scene()
  expect_error(rgl.spheres(0, 0, 0, radius = -1), "'radius' must be >= 0")
  expect_error(rgl.spheres(0, 0, 0, radius = "big"), "'radius'")
  expect_identical(rgl.scene(), before)
})

test_that("spheres drawn as meshes (outlines) still look like spheres", {
  close_all()
  local_device(80, 80)
  rgl.spheres(0, 0, 0, radius = 1, color = "white", lit = FALSE, front = "line",
              back = "cull")
  img <- snapshot_pixels("sphere-mesh")
  lit <- !colour_mask(img, c(0, 0, 0), tol = 0)
  expect_gt(sum(lit), 200)
  expect_lt(sum(lit), 0.6 * pi * (40 / sqrt(3) * sqrt(3))^2)  # lines, not a disc
})

test_that("a lit surface is shaded, and an NA height makes only a hole", {
  close_all()
  local_device(120, 120)
  x <- seq(-1, 1, length.out = 21)
  z <- seq(-1, 1, length.out = 21)
  y <- outer(x, z, function(a, b) 0.5 * exp(-2 * (a^2 + b^2)))
  rgl.clear("lights")
  rgl.light(theta = 45, phi = 45, specular = "black")
  rgl.viewpoint(phi = 60)
  rgl.surface(x, z, y, color = "white", specular = "black")
  full <- snapshot_pixels("surface")
  shade <- full[, , 1][!colour_mask(full, c(0, 0, 0), tol = 0)]
  expect_gt(length(shade), 3000)
  expect_gt(diff(range(shade)), 60)  # shaded, not flat

  y[6, 11] <- NA  # not the peak: the bounds, and so the view, stay the same
  rgl.clear()
  rgl.surface(x, z, y, color = "white", specular = "black")
  expect_identical(rgl.scene()$shapes$dropped, 4)
  holed <- snapshot_pixels("surface-hole")
  changed <- apply(abs(holed - full) > 3, c(1, 2), any)
  expect_gt(sum(changed), 10)
  # Only around the hole did anything change: normals elsewhere are as before.
  idx <- which(changed, arr.ind = TRUE)
  expect_lt(diff(range(idx[, "col"])), 20)
  expect_lt(diff(range(idx[, "row"])), 20)
  expect_true(all(is.finite(holed)))
})

test_that("decreasing x or z still gives upward front faces", {
  close_all()
  local_device(64, 64)
  y <- matrix(0, 3, 3)
  rgl.viewpoint(phi = 60)
  counts <- vapply(list(list(1:3, 1:3), list(3:1, 1:3), list(1:3, 3:1), list(3:1, 3:1)),
                   function(g) {
    rgl.clear()
    rgl.surface(g[[1]], g[[2]], y, color = "white", lit = FALSE, back = "cull")
    count_not(snapshot_pixels("surface-orientation"))
  }, numeric(1))
  expect_gt(min(counts), 500)
  expect_lte(max(counts) - min(counts), 2)
})

test_that("surface arguments are checked", {
  close_all()
  local_device()
  expect_error(rgl.surface(1:3, 1:2, matrix(0, 2, 2)), "'y' must be a 3 x 2 matrix")
  expect_error(rgl.surface(1, 1:2, matrix(0, 1, 2)), "'x' must be a numeric vector of at least 2")
  expect_error(rgl.surface(1:2, "a", matrix(0, 2, 2)), "'z'")
  expect_error(rgl.surface(1:2, 1:2, matrix("a", 2, 2)), "'y' must be numeric")
  expect_identical(nrow(rgl.scene()$shapes), 0L)
})

write_checker <- function(file) {
  img <- array(0, c(8, 8, 3))
  red <- (row(img[, , 1]) + col(img[, , 1])) %% 2 == 0
  img[, , 1] <- red
  img[, , 2] <- !red
  png::writePNG(img, file)
  file
}

test_that("a red/green checker texture shows both colours on surfaces and spheres", {
  close_all()
  local_device(96, 96)
  tex <- write_checker(tempfile(fileext = ".png"))
  rgl.viewpoint(phi = 90)
  rgl.surface(c(-1, 1), c(-1, 1), matrix(0, 2, 2), color = "white", lit = FALSE,
              texture = tex)
  img <- snapshot_pixels("checker-surface")
  reds <- sum(img[, , 1] > 150 & img[, , 2] < 100)
  greens <- sum(img[, , 2] > 150 & img[, , 1] < 100)
  expect_gt(reds, 500)
  expect_gt(greens, 500)
  expect_equal(reds / greens, 1, tolerance = 0.1)
  rgl.clear()
  rgl.spheres(0, 0, 0, radius = 1, color = "white", lit = FALSE, texture = tex)
  img <- snapshot_pixels("checker-sphere")
  expect_gt(sum(img[, , 1] > 150 & img[, , 2] < 100), 200)
  expect_gt(sum(img[, , 2] > 150 & img[, , 1] < 100), 200)
})

test_that("missing, non-PNG and corrupt textures are clear errors; the scene is unchanged", {
  close_all()
  local_device()
  before <- rgl.scene()
  expect_error(rgl.surface(1:2, 1:2, matrix(0, 2, 2), texture = "/no/such.png"),
               "'texture' names no file")
  text_file <- tempfile(fileext = ".png")
  writeLines("this is not an image", text_file)
  expect_error(rgl.spheres(0, 0, 0, texture = text_file), "is not a PNG file")
  good <- write_checker(tempfile(fileext = ".png"))
  broken <- tempfile(fileext = ".png")
  bytes <- readBin(good, "raw", file.size(good))
  writeBin(bytes[seq_len(length(bytes) - 30)], broken)
  expect_error(rgl.surface(1:2, 1:2, matrix(0, 2, 2), texture = broken), "broken PNG")
  expect_identical(rgl.scene(), before)
})

test_that("text of each justification sits right of, centred on and left of its anchor", {
  close_all()
  local_device(200, 60)
  rgl.points(c(-1, 1), c(0, 0), c(0, 0), color = "black", lit = FALSE)  # frames the view
  rgl.viewpoint(phi = 0)
  x_of <- function(justify) {
    rgl.pop()
    rgl.texts(0, 0, 0, "MMMM", justify = justify, color = "white")
    img <- snapshot_pixels(paste0("text-", justify))
    unname(centre_of(img, c(255, 255, 255), tol = 120)["x"])
  }
  rgl.texts(0, 0, 0, "x")  # replaced by each call of x_of()
  left <- x_of("left")
  centre <- x_of("center")
  right <- x_of("right")
  anchor <- 100.5
  expect_gt(left, anchor + 5)
  expect_equal(centre, anchor, tolerance = 0.03)
  expect_lt(right, anchor - 5)
  expect_error(rgl.texts(0, 0, 0, "a", justify = "top"), "'justify' must be one of")
})

test_that("classic adj places text like justify, and any fraction in between", {
  close_all()
  local_device(200, 60)
  rgl.points(c(-1, 1), c(0, 0), c(0, 0), color = "black", lit = FALSE)
  rgl.viewpoint(phi = 0)
  text_box <- function(...) {
    id <- rgl.texts(0, 0, 0, "MMMM", color = "white", ...)
    img <- snapshot_pixels("text-adj")
    rgl.pop()
    on <- img[, , 1] > 120
    c(x = unname(centre_of(img, c(255, 255, 255), tol = 120)["x"]),
      left = min(which(colSums(on) > 0)), right = max(which(colSums(on) > 0)),
      top = min(which(rowSums(on) > 0)), bottom = max(which(rowSums(on) > 0)))
  }
  expect_equal(text_box(adj = 0), text_box(justify = "left"))
  expect_equal(text_box(adj = 1), text_box(justify = "right"))
  expect_equal(text_box(), text_box(adj = c(0.5, 0.5)))
  quarter <- text_box(adj = 0.25)
  left <- text_box(adj = 0)
  width <- left[["right"]] - left[["left"]]
  expect_lte(abs(quarter[["left"]] - (left[["left"]] - width / 4)), 2.5)
  # A second value moves the text vertically: adj = c(0.5, 0) puts it above.
  up <- text_box(adj = c(0.5, 0))
  centred <- text_box()
  expect_lt(up[["bottom"]], centred[["bottom"]] - 3)
  expect_error(rgl.texts(0, 0, 0, "a", adj = NA), "'adj' must be one or two finite numbers")
  expect_error(rgl.texts(0, 0, 0, "a", adj = 1:3), "'adj'")
  expect_error(rgl.texts(0, 0, 0, "a", adj = 0, justify = "left"), "not both")
})

test_that("rgl.surface takes the heights as a plain vector too, as classic RGL did", {
  close_all()
  local_device(96, 96)
  y <- outer(1:4, 1:5, function(a, b) sin(a) + cos(b))
  rgl.surface(1:4, 1:5, y, color = "orange")
  as_matrix <- snapshot_pixels("surface-matrix")
  rgl.clear()
  rgl.surface(1:4, 1:5, as.vector(y), color = "orange")
  as_vector <- snapshot_pixels("surface-vector")
  expect_identical(c(as_vector), c(as_matrix))
  expect_error(rgl.surface(1:4, 1:5, 1:7), "'y' must be a 4 x 5 matrix")
})

test_that("a Greek label renders, and NA labels are skipped", {
  close_all()
  local_device(120, 60)
  rgl.texts(0, 0, 0, "\u03b1\u03b2\u03b3\u03b4", color = "white")
  img <- snapshot_pixels("greek")
  expect_gt(sum(img[, , 1] > 128), 40)
  rgl.texts(c(0, 1), c(0, 1), c(0, 1), c(NA, "b"))
  s <- rgl.scene()$shapes
  expect_identical(s$primitives, c(1, 1))
  expect_identical(s$dropped, c(0, 1))
  expect_error(rgl.texts(0, 0, 0), "'text' must hold at least one label")
  expect_error(rgl.texts(1:3, 1:3, 1:3, c("a", "b")), "do not recycle")
})
