# rgl 1.x's high-level plots: plot3d() (default and function methods), persp3d()
# (default and function methods): what they draw, what they return, and errors that
# name the argument and leave the scene as it was.

local_plot_device <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

scene_ids <- function() ids3d("all")$id

test_that("plot3d() draws points, decorates them and returns the ids by role", {
  local_plot_device()
  x <- c(1, 2, 3, 4)
  ids <- plot3d(x, x^2, -x, col = "red")
  expect_equal(names(ids), c("data", "axes", "xlab", "ylab", "zlab"))
  s <- rgl.scene()
  expect_equal(s$shapes$kind[s$shapes$id == ids[["data"]]], "points")
  expect_equal(s$shapes$vertices[s$shapes$id == ids[["data"]]], 4)
  expect_equal(s$bbox$id, ids[["axes"]])
  in_range <- function(r) sum(pretty(r, 5) >= r[1] & pretty(r, 5) <= r[2])
  expect_equal(s$bbox$ticks, c(in_range(c(1, 4)), in_range(c(1, 16)), in_range(c(-4, -1))))
  expect_true(s$bbox$draw_front)             # decorate3d(box = TRUE)
  expect_setequal(ids3d()$id, ids[c("data", "xlab", "ylab", "zlab")])
  # The decorations stay out of the data's box; aspect = TRUE makes it a cube.
  expect_equal(par3d("bbox"), c(1, 4, 1, 16, -4, -1))
  ext <- c(3, 15, 3)
  expect_equal(par3d("scale"), sqrt(sum(ext^2) / 3) / ext)
})

test_that("plot3d() starts a new plot unless add = TRUE", {
  local_plot_device()
  plot3d(1:3, 1:3, 1:3)
  first <- ids3d()$id
  ids <- plot3d(c(0, 5), c(0, 5), c(0, 5), type = "l", add = TRUE, col = "blue")
  expect_equal(names(ids), "data")            # add: no decorations
  expect_true(all(first %in% ids3d()$id))
  expect_equal(par3d("bbox"), c(0, 5, 0, 5, 0, 5))
  ids <- plot3d(1:2, 1:2, 1:2, decorate = FALSE)
  expect_equal(ids3d()$id, unname(ids["data"]))
  expect_null(rgl.scene()$bbox)
})

test_that("plot3d() types s, h, l and n draw what rgl draws", {
  local_plot_device()
  x <- c(0, 1, 2)
  y <- c(0, 2, 1)
  z <- c(1, 3, 2)
  ids <- plot3d(x, y, z, type = "s", decorate = FALSE, aspect = FALSE)
  # radius = avgscale * size / 60: the root mean square extent times 3 / 60.
  r <- sqrt(sum(c(2, 2, 2)^2) / 3) * 3 / 60
  expect_equal(par3d("bbox"), c(-r, 2 + r, -r, 2 + r, 1 - r, 3 + r))
  ids <- plot3d(x, y, z, type = "h", decorate = FALSE)
  row <- rgl.scene()$shapes
  expect_equal(row$kind, "lines")
  expect_equal(row$primitives, 3)
  expect_equal(par3d("bbox"), c(0, 2, 0, 2, 0, 3))  # down to z = 0
  ids <- plot3d(x, y, z, type = "l", decorate = FALSE)
  expect_equal(rgl.scene()$shapes$primitives, 2)
  ids <- plot3d(x, y, z, type = "n")
  expect_true("data" %in% names(ids))
  expect_equal(par3d("bbox"), c(0, 2, 0, 2, 1, 3))
  expect_false(any(rgl.scene()$shapes$kind == "points"))
})

test_that("plot3d() takes xyz.coords() input and labels the axes as rgl does", {
  local_plot_device()
  d <- data.frame(a = 1:3, b = c(2, 5, 3), c = c(0, 1, 0))
  ids <- plot3d(d)
  expect_equal(par3d("bbox"), c(1, 3, 2, 5, 0, 1))
  m <- cbind(1:4, 4:1, c(0, 2, 0, 2))
  plot3d(m, type = "s", radius = 0.5, aspect = FALSE, decorate = FALSE)
  # The spheres' extent is their radius over the scale the first plot left
  # (1.08, 0.72, 2.16): rgl 1.0.1's box for the same calls.
  expect_equal(par3d("bbox"), c(0.5370899, 4.4629102, 0.3056349, 4.6943650, -0.2314550,
                                2.2314551), tolerance = 1e-6)
  u <- 1:5
  v <- (1:5)^2
  w <- rev(u)
  plot3d(w ~ u + v, decorate = FALSE)
  expect_equal(par3d("bbox"), c(1, 5, 1, 25, 1, 5))
  # The labels: deparsed arguments (xyz.coords()), or the ones given.
  xyz <- rglvtk:::plot_coords(u, v, w, list(x = "u", y = "v", z = "w"))
  expect_equal(c(xyz$xlab, xyz$ylab, xyz$zlab), c("u", "v", "w"))
})

test_that("plot3d() with limits draws in a clipping subscene", {
  local_plot_device()
  root <- currentSubscene3d()
  ids <- plot3d(1:10, 1:10, 1:10, xlim = c(2, 8), zlim = c(NA, 5))
  expect_true(all(c("clipregion", "clipplanes", "data") %in% names(ids)))
  expect_equal(currentSubscene3d(), root)
  expect_true(ids[["clipregion"]] %in% subsceneInfo()$children)
  expect_true(ids[["data"]] %in% ids3d(subscene = ids[["clipregion"]])$id)
  ids <- plot3d(1:3, 1:3, 1:3, forceClipregion = TRUE)
  expect_true("clipregion" %in% names(ids))
  expect_false("clipplanes" %in% names(ids))
})

test_that("plot3d() errors name the argument and leave the plot as it was", {
  local_plot_device()
  plot3d(1:3, 1:3, 1:3)
  before <- scene_ids()
  bbox <- rgl.scene()$bbox$id
  expect_error(plot3d(1:3, 1:3, 1:3, type = "q"), "'type'")
  expect_error(plot3d(1:3, 1:3, 1:3, col = "no such colour"), "'col'")
  expect_error(plot3d(1:3, 1:3, 1:3, lwd = -1, type = "l"), "'lwd'")
  expect_error(plot3d(1:3, 1:3, 1:3, add = NA), "'add'")
  expect_error(plot3d(1:3, 1:3, 1:3, aspect = "wide"), "'aspect'")
  expect_error(plot3d(1:3, 1:3, 1:3, xlim = 1), "'xlim'")
  expect_error(plot3d(1:3, 1:3, 1:3, type = "s", radius = -1), "'radius'")
  expect_error(plot3d(1:3, 1:3, 1:3, shininess = "high"), "shininess")
  expect_error(plot3d(letters[1:3], 1:3, 1:3), "'x'")
  expect_equal(scene_ids(), before)
  expect_equal(rgl.scene()$bbox$id, bbox)
})

test_that("persp3d() draws a surface over a grid and decorates it", {
  local_plot_device()
  x <- 1:4
  y <- 1:3
  z <- outer(x, y)
  ids <- persp3d(x, y, z, col = "lightblue")
  expect_equal(names(ids)[1:2], c("surface", "axes"))
  expect_true(all(c("xlab", "ylab", "zlab") %in% names(ids)))
  s <- rgl.scene()
  expect_equal(s$shapes$kind[s$shapes$id == ids[["surface"]]], "surface")
  expect_equal(s$shapes$primitives[s$shapes$id == ids[["surface"]]], 6)
  expect_equal(par3d("bbox"), c(1, 4, 1, 3, 1, 12))
  # z alone: x and y over [0, 1]; a list; add = TRUE keeps the plot.
  persp3d(z = z)
  expect_equal(par3d("bbox"), c(0, 1, 0, 1, 1, 12))
  persp3d(list(x = x * 10, y = y, z = z))
  expect_equal(par3d("bbox"), c(10, 40, 1, 3, 1, 12))
  ids <- persp3d(x, y, -z, add = TRUE, front = "lines")
  expect_equal(names(ids), "surface")
  expect_equal(par3d("bbox"), c(1, 40, 1, 3, -12, 12))
})

test_that("persp3d() draws a parametric surface from matrices", {
  local_plot_device()
  s <- matrix(seq(0, 1, length.out = 5), 5, 4)
  t <- matrix(seq(0, 1, length.out = 4), 5, 4, byrow = TRUE)
  ids <- persp3d(cos(2 * pi * t) * (1 + s), sin(2 * pi * t) * (1 + s), s, col = "red",
                 axes = FALSE, box = FALSE)
  row <- rgl.scene()$shapes
  row <- row[row$id == ids[["surface"]], ]
  expect_equal(row$kind, "surface")
  expect_equal(row$primitives, 4 * 3)
  expect_equal(row$vertices, 5 * 4)
  # A missing node drops only the quads around it.
  zz <- s
  zz[3, 2] <- NA
  ids2 <- persp3d(cos(2 * pi * t) * (1 + s), sin(2 * pi * t) * (1 + s), zz, add = TRUE)
  row2 <- rgl.scene()$shapes
  row2 <- row2[row2$id == ids2[["surface"]], ]
  expect_equal(c(row2$primitives, row2$dropped), c(12 - 4, 4))
  # No axes: the axis labels float on rgl's invisible decoration, without ticks.
  expect_equal(rgl.scene()$bbox$ticks, c(0L, 0L, 0L))
})

test_that("persp3d() errors name the argument and leave the plot as it was", {
  local_plot_device()
  persp3d(1:3, 1:3, diag(3))
  before <- scene_ids()
  expect_error(persp3d(3:1, 1:3, diag(3)), "'x'")
  expect_error(persp3d(1:3, c(1, 1, 2), diag(3)), "'y'")
  expect_error(persp3d(matrix(1, 2, 2), 1:2, matrix(1, 3, 3)), "'x'")
  expect_error(persp3d(1:3, 1:3, "z"), "'z'")
  expect_error(persp3d(1:3, 1:3, diag(3), add = "yes"), "'add'")
  expect_error(persp3d(1:3, 1:3, diag(3), color = "nope"), "'color'")
  expect_equal(scene_ids(), before)
})

test_that("persp3d.function() evaluates heights, labels and colours as rgl does", {
  local_plot_device()
  f <- function(u, v) u + 2 * v
  ids <- persp3d(f, xlim = c(0, 2), ylim = c(0, 1), n = c(3, 5))
  expect_equal(par3d("bbox"), c(0, 2, 0, 1, 0, 4))
  row <- rgl.scene()$shapes
  expect_equal(row$primitives[row$id == ids[["surface"]]], 2 * 4)
  # plot3d() of a function is persp3d(); a palette function colours by height.
  ids <- plot3d(f, col = grDevices::rainbow, n = 4)
  expect_true("surface" %in% names(ids))
  g <- function(s, t) cbind(x = s, y = t, z = s * t)
  ids <- persp3d(g, slim = c(0, 2), n = 3, axes = FALSE)
  expect_equal(par3d("bbox"), c(0, 2, 0, 1, 0, 2))
  expect_error(persp3d(f, normal = function(u, v) cbind(0, 0, 1)), "'normal'")
  # rgl's material name color works as col does.
  ids <- persp3d(function(x, y) x * y, color = "orange", n = 5)
  expect_equal(material3d("color", id = ids[["surface"]]), "#FFA500")
  expect_error(persp3d(f, n = 1), "'n'")
  expect_error(persp3d(function(u, v) 1, n = 3), "'x'")
})

test_that("persp3d.function() draws the normals and texture coordinates it is given", {
  local_plot_device()
  f <- function(u, v) u + v
  flat_up <- function(u, v) cbind(0, 0, rep(1, length(u)))
  ids <- persp3d(f, n = 4, normal = flat_up, texcoords = function(u, v) cbind(u, v))
  expect_true("surface" %in% names(ids))
  # A matrix with a row per grid point does as well as a function.
  grid <- expand.grid(u = seq(0, 1, length.out = 4), v = seq(0, 1, length.out = 4))
  ids <- persp3d(f, n = 4, normal = as.matrix(flat_up(grid$u, grid$v)))
  expect_true("surface" %in% names(ids))
  before <- scene_ids()
  expect_error(persp3d(f, n = 4, normal = "up"), "'normal'")
  expect_error(persp3d(f, n = 4, texcoords = function(u, v) cbind(u, v, 0)), "'texcoords'")
  expect_error(persp3d(f, n = 4, texcoords = matrix(0, 15, 2)), "'texcoords'.*16 x 2")
  expect_equal(scene_ids(), before)
  # Given normals shade a tilted plane as if it were flat: one colour over the face.
  clear3d()
  persp3d(f, n = 4, normal = flat_up, col = "steelblue", axes = FALSE, box = FALSE,
          xlab = "", ylab = "", zlab = "")
  view3d(20, 30)
  img <- snapshot_pixels("persp3d-normals")
  face <- !colour_mask(img, c(255, 255, 255), tol = 0)
  shades <- img[, , 3][face]
  expect_gt(length(shades), 200)
  expect_lt(diff(range(shades)), 3)
})

test_that("surface3d(flip = TRUE) puts the front on the lower side, as rgl does", {
  local_plot_device()
  view3d(0, 0)  # the x-y plane face on, from +z
  z <- matrix(0, 5, 5)
  up <- surface3d(1:5, 1:5, z, color = "red", front = "fill", back = "lines", lit = FALSE)
  filled <- sum(colour_mask(snapshot_pixels("flip-no"), c(255, 0, 0), tol = 10))
  pop3d(id = up)
  surface3d(1:5, 1:5, z, color = "red", front = "fill", back = "lines", lit = FALSE,
            flip = TRUE)
  lined <- sum(colour_mask(snapshot_pixels("flip-yes"), c(255, 0, 0), tol = 10))
  expect_gt(filled, 2000)
  expect_gt(lined, 0)
  expect_lt(lined, filled / 3)
  before <- scene_ids()
  expect_error(surface3d(1:5, 1:5, z, flip = NA), "'flip'")
  expect_error(persp3d(1:5, 1:5, z, flip = "yes"), "'flip'")
  expect_equal(scene_ids(), before)
})

test_that("faces drawn as lines take lwd, as rgl's do, and as points the size", {
  local_plot_device()
  view3d(0, 0)
  square <- function(...) quads3d(c(-1, 1, 1, -1), c(-1, -1, 1, 1), 0, color = "black",
                                  lit = FALSE, ...)
  ink <- function() sum(colour_mask(snapshot_pixels("faces-as-lines"), c(0, 0, 0), tol = 60))
  id <- square(front = "lines", back = "lines", lwd = 1, size = 9)
  thin <- ink()
  pop3d(id = id)
  square(front = "lines", back = "lines", lwd = 5, size = 1)
  thick <- ink()
  expect_gt(thin, 100)
  expect_gt(thick, 3 * thin)
})
