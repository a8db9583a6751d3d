# rgl.sprites: squares parallel to the screen, of side `radius` (classic
# RGL's meaning), facing the viewer from every direction.

# Points at the corners of [-1, 1]^3 fix the framing, so that scenes with
# different shapes are drawn from the same camera.
frame_cube <- function() {
  rgl.points(c(-1, 1), c(-1, 1), c(-1, 1), color = "black", lit = FALSE)
}

test_that("a sprite of radius 1 is the 1 x 1 square a quad facing the viewer draws", {
  close_all()
  local_device(64, 64)
  rgl.viewpoint(phi = 0, fov = 0)
  frame_cube()
  id <- rgl.sprites(0, 0, 0, color = "red", lit = FALSE)
  expect_identical(rgl.ids()$type, c("points", "sprites"))
  expect_identical(rgl.ids()$id[2], id)
  sprite <- snapshot_pixels("sprite-square")
  rgl.pop()
  rgl.quads(c(-0.5, 0.5, 0.5, -0.5), c(-0.5, -0.5, 0.5, 0.5), rep(0, 4), color = "red",
            lit = FALSE)
  quad <- snapshot_pixels("quad-square")
  red <- colour_mask(sprite, c(255, 0, 0))
  expect_gt(sum(red), 100)
  expect_identical(red, colour_mask(quad, c(255, 0, 0)))
})

test_that("sprites turn to face the viewer and shrink with distance in perspective", {
  close_all()
  local_device(96, 96)
  frame_cube()
  rgl.viewpoint(theta = 0, phi = 0, fov = 0)
  rgl.sprites(0, 0, 0, radius = 1, color = "white", lit = FALSE)
  ahead <- colour_mask(snapshot_pixels("sprite-ahead"), c(255, 255, 255))
  # Seen from anywhere, the same square: as many pixels, in a full
  # axis-aligned block (rows and columns of the same span).
  for (view in list(c(60, 40), c(-135, -70), c(200, 89))) {
    rgl.viewpoint(theta = view[1], phi = view[2], fov = 0)
    turned <- colour_mask(snapshot_pixels("sprite-turned"), c(255, 255, 255))
    expect_equal(sum(turned), sum(ahead), tolerance = 0.08, label = toString(view))
    rows <- which(rowSums(turned) > 0)
    cols <- which(colSums(turned) > 0)
    # (A framing point in front may hide a pixel.)
    expect_gte(sum(turned), length(rows) * length(cols) - 2, label = toString(view))
  }
  # Perspective: the nearer of two equal sprites is larger.
  rgl.clear()
  frame_cube()
  rgl.viewpoint(theta = 0, phi = 0, fov = 60)
  rgl.sprites(c(-0.5, 0.5), c(0, 0), c(1, -1), radius = 0.5, color = c("red", "green"),
              lit = FALSE)
  img <- snapshot_pixels("sprite-depth")
  expect_gt(sum(colour_mask(img, c(255, 0, 0))), 1.5 * sum(colour_mask(img, c(0, 255, 0))))
})

test_that("radius, colour and alpha recycle per sprite; non-finite sprites are dropped", {
  close_all()
  local_device(256, 128)
  rgl.viewpoint(phi = 0, fov = 0)
  rgl.sprites(c(-3, -1, 1, 3, NA, 5), rep(0, 6), rep(0, 6), radius = c(1, 0.5),
              color = c("red", "blue"), lit = FALSE)
  s <- rgl.scene()
  expect_identical(s$shapes$kind, "sprites")
  expect_identical(s$shapes$primitives, 5)
  expect_identical(s$shapes$dropped, 1)
  expect_identical(s$shapes$vertices, 20)
  # Bounds hold every square however it turns: centre +- radius / sqrt(2).
  h <- 1 / sqrt(2)
  expect_equal(s$bounds, c(-3 - h, 5 + h / 2, -h, h, -h, h))
  img <- snapshot_pixels("sprites-recycled")
  # Radius and colour recycle by the sprite's place in the data: red ones
  # (side 1) at x = -3 and 1, blue ones (side 0.5) at x = -1, 3 and 5.
  runs <- function(rgb) {
    r <- rle(colour_mask(img, rgb)[64, ])
    r$lengths[r$values]
  }
  red <- runs(c(255, 0, 0))
  blue <- runs(c(0, 0, 255))
  expect_length(red, 2)
  expect_length(blue, 3)
  expect_equal(mean(red) / mean(blue), 2, tolerance = 0.1)
  expect_lt(which(colour_mask(img, c(255, 0, 0))[64, ])[1],
            which(colour_mask(img, c(0, 0, 255))[64, ])[1])
  rgl.clear()
  rgl.sprites(c(-1, 1), c(0, 0), c(0, 0), color = "white", alpha = c(1, 0.5), lit = FALSE)
  expect_true(rgl.scene()$shapes$translucent)
  img <- snapshot_pixels("sprites-alpha")
  expect_gt(sum(colour_mask(img, c(255, 255, 255))), 100)
  expect_gt(sum(colour_mask(img, c(128, 128, 128), tol = 2)), 100)
  rgl.pop()
  expect_identical(nrow(rgl.ids()), 0L)
})

test_that("translucent particle sprites blend the same in either order", {
  close_all()
  local_device(64, 64)
  particle <- system.file("textures", "particle.png", package = "rglvtk")
  expect_true(file.exists(particle))
  rgl.viewpoint(phi = 0, fov = 0)
  frame_cube()
  near <- function() rgl.sprites(0.2, 0, 0.5, radius = 1.5, color = "red", alpha = 0.7,
                                 lit = FALSE, texture = particle, textype = "alpha")
  far <- function() rgl.sprites(-0.2, 0, -0.5, radius = 1.5, color = "blue", alpha = 0.7,
                                lit = FALSE, texture = particle, textype = "alpha")
  near()
  far()
  expect_true(rgl.scene()$pipeline$depth.peeling)
  one <- snapshot_pixels("particles-near-first")
  rgl.pop()
  rgl.pop()
  far()
  near()
  other <- snapshot_pixels("particles-far-first")
  expect_lt(max(abs(one - other)), 3)
  # Soft discs: bright at the middle, fading out towards the square's edge.
  expect_gt(one[32, 32, 1], 80)
  expect_gt(one[32, 32, 3], 10)
  expect_lt(max(one[32, 2:5, ]), 10)
  expect_gt(length(unique(round(one[32, , 1]))), 10)
})

test_that("one set of translucent sprites is sorted back to front: as exact as peeling", {
  close_all()
  local_device(96, 96)
  particle <- system.file("textures", "particle.png", package = "rglvtk")
  set.seed(7)
  n <- 60
  rgl.spheres(0, 0, 0, radius = 0.4, color = "grey60", lit = FALSE)
  rgl.sprites(rnorm(n), rnorm(n), rnorm(n), radius = 0.8, color = rainbow(n), alpha = 0.6,
              lit = FALSE, texture = particle, textype = "alpha")
  p <- rgl.scene()$pipeline
  expect_true(p$ordered.sprites)
  expect_false(p$ordered.surface)
  expect_false(p$depth.peeling)
  rgl.quality(peels = 100)
  differs <- function(a, b) mean(apply(abs(a - b), c(1, 2), max) > 3)
  for (v in list(c(0, 15, 60), c(140, -40, 60), c(250, 70, 0))) {
    label <- paste(v, collapse = "/")
    rgl.viewpoint(theta = v[1], phi = v[2], fov = v[3])
    sorted <- snapshot_pixels("sprites-sorted")
    # A second translucent shape (invisible) makes the scene depth-peeled.
    rgl.points(0, 0, 0, alpha = 0)
    expect_true(rgl.scene()$pipeline$depth.peeling, label = label)
    peeled <- snapshot_pixels("sprites-peeled")
    rgl.quality(transparency = "fifo")
    stacked <- snapshot_pixels("sprites-stack-order")
    rgl.quality(transparency = "peel")
    rgl.pop()
    expect_lt(differs(sorted, peeled), 0.003, label = paste("sorted vs peeled at", label))
    expect_gt(differs(stacked, peeled), 0.01, label = paste("data order vs peeled at", label))
  }
})

test_that("lit sprites face the headlight from any view; outlines follow the turn", {
  close_all()
  local_device(64, 64)
  frame_cube()
  rgl.clear("lights")
  rgl.light(viewpoint.rel = TRUE, specular = "black")  # a headlight
  rgl.sprites(0, 0, 0, radius = 1.2, color = "white", specular = "black")
  lit_colour <- function(theta, phi) {
    rgl.viewpoint(theta = theta, phi = phi, fov = 0)
    img <- snapshot_pixels("sprite-lit")
    inside <- img[, , 1] > 5
    expect_gt(sum(inside), 200)
    mean(img[, , 1][inside])
  }
  ahead <- lit_colour(0, 0)
  expect_gt(ahead, 200)  # the normal points at the headlight: fully lit
  expect_equal(lit_colour(120, -50), ahead, tolerance = 0.05)
  # One-sided outlines: the sprite's front faces the viewer.
  rgl.clear()
  frame_cube()
  rgl.sprites(0, 0, 0, radius = 1.2, color = "white", lit = FALSE, front = "line",
              back = "cull")
  rgl.viewpoint(theta = 70, phi = 30, fov = 0)
  img <- snapshot_pixels("sprite-outline")
  expect_gt(count_not(img), 40)
  expect_identical(img[32, 32, ], c(0, 0, 0))
})

test_that("bad sprite arguments are clear errors and leave the scene unchanged", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  before <- rgl.scene()
  expect_error(rgl.sprites(0, 0, 0, radius = -1), "'radius' must be >= 0")
  expect_error(rgl.sprites(0, 0, 0, radius = "big"), "'radius' must be numbers >= 0")
  expect_error(rgl.sprites(0, 0, 0, radius = numeric()), "'radius'")
  expect_error(rgl.sprites("a", 0, 0), "'x' must be numeric")
  expect_error(rgl.sprites(1:2, 1:3, 1:2), "lengths differ")
  expect_error(rgl.sprites(0, 0, 0, colour = "red"), "unknown material argument 'colour'")
  expect_error(rgl.sprites(0, 0, 0, texture = "/no/such.png"), "'texture' names no file")
  not_png <- tempfile(fileext = ".png")
  writeLines("text", not_png)
  expect_error(rgl.sprites(0, 0, 0, texture = not_png), "is not a PNG file")
  expect_identical(rgl.scene(), before)
  # NA radius drops the sprite, as NA coordinates do.
  rgl.sprites(c(0, 1), c(0, 1), c(0, 1), radius = c(NA, 1))
  expect_identical(rgl.scene()$shapes$primitives[2], 1)
})

test_that("rgl.sprites opens a device when none is open", {
  close_all()
  withr::defer(close_all())
  expect_identical(rgl.cur(), 0L)
  id <- rgl.sprites(0, 0, 0)
  expect_gt(rgl.cur(), 0L)
  expect_identical(rgl.ids()$id, id)
})
