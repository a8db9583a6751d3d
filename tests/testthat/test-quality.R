crossing_quads <- function(order) {
  red <- function() rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(-1, 1, 1, -1), color = "red",
                              alpha = 0.5, lit = FALSE)
  blue <- function() rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), c(1, -1, -1, 1),
                               color = "blue", alpha = 0.5, lit = FALSE)
  rgl.clear()
  if (order == "red first") { red(); blue() } else { blue(); red() }
  img <- snapshot_pixels(paste("crossing", order))
  list(left = img[32, 16, ], right = img[32, 48, ])
}

test_that("crossing translucent quads composite exactly in both push orders", {
  close_all()
  local_device(64, 64)
  rgl.viewpoint(phi = 0, fov = 0)
  for (order in c("red first", "blue first")) {
    px <- crossing_quads(order)
    # Left half: blue in front of red; right half: red in front of blue.
    expect_equal(px$left, c(64, 0, 128), tolerance = 0.02, info = order)
    expect_equal(px$right, c(128, 0, 64), tolerance = 0.02, info = order)
  }
})

test_that("the thesis's FIFO order depends on the stack (the draft preset)", {
  close_all()
  local_device(64, 64)
  rgl.quality("draft")
  rgl.viewpoint(phi = 0, fov = 0)
  a <- crossing_quads("red first")
  b <- crossing_quads("blue first")
  expect_equal(a$left, a$right)      # the later quad is on top everywhere
  expect_false(isTRUE(all.equal(a$left, b$left)))
  expect_true(rgl.scene()$pipeline$fifo)
})

test_that("three stacked translucent layers look the same pushed in either order", {
  close_all()
  local_device(64, 64)
  layer <- function(z, colour) {
    rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(z, 4), color = colour, alpha = 0.4,
              lit = FALSE)
  }
  layers <- list(list(-0.5, "red"), list(0, "green"), list(0.5, "blue"))
  pictures <- lapply(list(1:3, 3:1, c(2, 3, 1)), function(o) {
    rgl.clear()
    for (i in o) do.call(layer, layers[[i]])
    snapshot_pixels("layers")
  })
  expect_lt(max(abs(pictures[[1]] - pictures[[2]])), 3)
  expect_lt(max(abs(pictures[[1]] - pictures[[3]])), 3)
})

test_that("peeling runs only while a translucent shape is on the stack", {
  close_all()
  local_device()
  rgl.points(0, 0, 0)
  p <- rgl.scene()$pipeline
  expect_false(p$translucent)
  expect_false(p$depth.peeling)
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), alpha = 0.5)
  p <- rgl.scene()$pipeline
  expect_true(p$depth.peeling)
  expect_identical(p$peels, 8L)
  rgl.pop()
  expect_false(rgl.scene()$pipeline$depth.peeling)
})

test_that("only what a scene calls for runs: opaque, translucent, fogged and unlit scenes", {
  close_all()
  local_device()
  rgl.points(0, 0, 0, lit = FALSE)
  rgl.triangles(tri_x, tri_y, tri_z, lit = FALSE)
  p <- rgl.scene()$pipeline
  expect_identical(c(p$with.normals, p$fogged.shapes, p$ambient.shaders,
                     p$with.texture.coordinates, p$view.dependent), c(0, 0, 0, 0, 0))
  expect_false(p$bbox)
  rgl.triangles(tri_x, tri_y, tri_z)  # lit: normals
  expect_identical(rgl.scene()$pipeline$with.normals, 1)
  rgl.triangles(tri_x, tri_y, tri_z, emission = "red")  # an ambient term: a shader addition
  expect_identical(rgl.scene()$pipeline$ambient.shaders, 1)
  rgl.bg(fogtype = "exp2")
  expect_identical(rgl.scene()$pipeline$fogged.shapes, 4)
  rgl.bbox()
  expect_true(rgl.scene()$pipeline$bbox)
  rgl.spheres(0, 0, 0)
  expect_identical(rgl.scene()$pipeline$sphere.imposters, 1)
})

test_that("presets and settings change the reported pipeline", {
  close_all()
  local_device()
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), alpha = 0.5)
  rgl.spheres(0, 0, 0)
  old <- rgl.quality("best")
  expect_identical(old$transparency, "peel")
  p <- rgl.scene()$pipeline
  expect_true(p$ssaa)
  expect_identical(p$peels, 100L)
  rgl.quality("draft")
  p <- rgl.scene()$pipeline
  expect_false(p$depth.peeling)
  expect_true(p$fifo)
  rgl.quality("default", antialias = "fxaa", spheres = "mesh", segments = 12)
  p <- rgl.scene()$pipeline
  expect_true(p$fxaa)
  expect_identical(p$sphere.imposters, 0)
  expect_identical(rgl.quality()$segments, 12L)
  expect_error(rgl.quality("ultra"), "'quality' must be one of")
  expect_error(rgl.quality(peels = 0), "'peels'")
  expect_error(rgl.quality(antialias = "msaa"), "'antialias'")
  expect_identical(rgl.quality()$segments, 12L)  # unchanged by the errors
  expect_error(rgl.open(quality = list(colour = 1)), "unknown quality setting 'colour'")
})

test_that("supersampling smooths edges and keeps sizes; FXAA renders", {
  close_all()
  local_device(64, 64)
  rgl.triangles(tri_x, tri_y, tri_z, color = "white", lit = FALSE)
  rgl.points(c(-1, 1), c(1, 1), c(0, 0), color = "white", size = 3, lit = FALSE)
  plain <- snapshot_pixels("aa-none")
  rgl.quality(antialias = "ssaa")
  ssaa <- snapshot_pixels("aa-ssaa")
  grey <- function(img) sum(img[, , 1] > 20 & img[, , 1] < 235)
  expect_lt(grey(plain), 5)           # hard edges
  expect_gt(grey(ssaa), 40)           # smoothed edges
  expect_lt(abs(sum(ssaa[, , 1]) - sum(plain[, , 1])) / sum(plain[, , 1]), 0.05)  # same area
  expect_identical(dim(ssaa), dim(plain))
  rgl.quality(antialias = "fxaa")
  fxaa <- snapshot_pixels("aa-fxaa")
  expect_gt(count_not(fxaa), 0.8 * count_not(plain))  # not black
})

test_that("the PNG level of the quality settings is used by snapshots", {
  close_all()
  local_device(64, 64)
  rgl.triangles(tri_x, tri_y, tri_z, color = c("red", "green", "blue"), lit = FALSE)
  f0 <- tempfile(fileext = ".png")
  f9 <- tempfile(fileext = ".png")
  rgl.quality(png = 0)
  rgl.snapshot(f0)
  rgl.quality(png = 9)
  rgl.snapshot(f9)
  expect_gt(file.size(f0), file.size(f9))
  expect_identical(png::readPNG(f0), png::readPNG(f9))
})

# A folded translucent height field in front of and around an opaque sphere:
# several layers deep from most directions.
folded_surface <- function(x = seq(-3, 3, length.out = 60), alpha = 0.4, color = "#cc3333",
                           ...) {
  z <- seq(3, -3, length.out = 50)  # a decreasing axis too
  y <- outer(x, z, function(a, b) 2 * sin(2 * a) * cos(2 * b) + 0.1 * a * b)
  rgl.surface(x, z, y, color = color, alpha = alpha, ...)
}

test_that("one translucent surface is drawn back to front: as exact as peeling, without it", {
  close_all()
  local_device(160, 160)
  rgl.light(theta = 30, phi = 40)
  rgl.spheres(0, 0, 0, radius = 0.8, color = "blue")
  folded_surface()
  p <- rgl.scene()$pipeline
  expect_true(p$ordered.surface)
  expect_false(p$depth.peeling)
  rgl.quality(peels = 100)
  views <- list(c(0, 15, 60), c(135, 30, 60), c(250, -30, 60), c(10, 90, 60), c(30, -90, 60),
                c(70, 2, 0), c(200, 40, 0), c(0, 0, 120))
  for (v in views) {
    label <- paste(v, collapse = "/")
    rgl.viewpoint(theta = v[1], phi = v[2], fov = v[3])
    ordered <- snapshot_pixels("ordered")
    # A second translucent shape (invisible, at a grid node so the framing
    # stays) makes the scene depth-peeled: the exact reference.
    rgl.points(-3, 2 * sin(-6) * cos(6) + 0.9, 3, alpha = 0)
    expect_true(rgl.scene()$pipeline$depth.peeling, info = label)
    peeled <- snapshot_pixels("peeled")
    rgl.quality(transparency = "fifo")
    stacked <- snapshot_pixels("stack-order")
    rgl.quality(transparency = "peel")
    rgl.pop()
    differs <- function(a, b) mean(apply(abs(a - b), c(1, 2), max) > 3)
    expect_lt(differs(ordered, peeled), 0.002, label = paste("ordered vs peeled at", label))
    if (v[2] == 15) {
      # The stack's order is visibly wrong here: the comparison can tell.
      expect_gt(differs(stacked, peeled), 0.01, label = "stack order vs peeled")
    }
  }
})

test_that("back-to-front drawing is used only where it is exact", {
  close_all()
  local_device(32, 32)
  ordered <- function() rgl.scene()$pipeline$ordered.surface
  peeling <- function() rgl.scene()$pipeline$depth.peeling
  folded_surface()
  expect_true(ordered())
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), alpha = 0.5)  # two translucent shapes
  expect_false(ordered())
  expect_true(peeling())
  rgl.pop()
  expect_true(ordered())
  rgl.quality(transparency = "fifo")
  expect_false(ordered())
  expect_false(peeling())
  rgl.quality(transparency = "peel")
  rgl.clear()
  folded_surface(x = c(-3, -1, -2, 0, 3))  # x not monotone: a vertical line may cross it twice
  expect_false(ordered())
  expect_true(peeling())
  rgl.clear()
  folded_surface(front = "line")  # outlines
  expect_false(ordered())
  rgl.clear()
  folded_surface(smooth = FALSE, color = rainbow(60 * 50), lit = FALSE)  # colours per face
  expect_false(ordered())
  rgl.clear()
  # Lit, the flat colours stay at the vertices and each triangle takes its last vertex's
  # (the same in either order): exact.
  folded_surface(smooth = FALSE, color = rainbow(60 * 50))
  expect_true(ordered())
  rgl.clear()
  folded_surface(alpha = 1)  # opaque: nothing to order
  expect_false(ordered())
  expect_false(peeling())
})
