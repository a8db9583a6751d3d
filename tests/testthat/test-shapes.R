# Picture tests of the primitive shapes. The default view looks at the data
# from the front (+z), slightly from above.

test_that("an unlit red triangle covers red pixels over black; pop removes it", {
  close_all()
  local_device(64, 64)
  rgl.triangles(tri_x, tri_y, tri_z, color = "red", lit = FALSE)
  img <- snapshot_pixels("red-triangle")
  red <- sum(colour_mask(img, c(255, 0, 0), tol = 0))
  expect_gt(red, 0.12 * 64 * 64)
  # Only red and background: no other colour bleeds in.
  expect_identical(red + sum(colour_mask(img, c(0, 0, 0), tol = 0)), 64L * 64L)
  # Wider at the bottom than at the top: the apex points up.
  rows <- which(rowSums(colour_mask(img, c(255, 0, 0))) > 0)
  expect_gt(sum(colour_mask(img, c(255, 0, 0))[max(rows), ]),
            sum(colour_mask(img, c(255, 0, 0))[min(rows), ]))
  rgl.pop()
  expect_all_pixels(snapshot_pixels("popped"), c(0, 0, 0), tol = 0)
})

test_that("a triangle with one NA vertex is dropped while its neighbour stays", {
  close_all()
  local_device(96, 64)
  x <- c(tri_x - 1.2, tri_x + 1.2)
  y <- c(tri_y, tri_y)
  z <- c(NA, 0, 0, 0, 0, 0)
  rgl.triangles(x, y, z, color = "white", lit = FALSE)
  s <- rgl.scene()
  expect_identical(s$shapes$primitives, 1)
  expect_identical(s$shapes$dropped, 1)
  img <- snapshot_pixels("na-triangle")
  white <- colour_mask(img, c(255, 255, 255))
  expect_gt(sum(white), 200)
  # The remaining triangle is centred in the view (it is all the data).
  expect_equal(unname(centre_of(img, c(255, 255, 255))["x"]), 48.5, tolerance = 0.05)
  # NaN and Inf drop their primitives too; all-NA input draws nothing.
  rgl.clear()
  rgl.points(c(0, NaN, Inf, -Inf, 1), c(0, 0, 0, 0, 1), c(0, 0, 0, 0, 0))
  expect_identical(rgl.scene()$shapes$primitives, 2)
  rgl.points(NA, NA, NA)
  expect_identical(rgl.scene()$shapes$primitives, c(2, 0))
  expect_identical(rgl.scene()$bounds, c(0, 1, 0, 1, 0, 0))
})

test_that("alpha 0.5 white over black is mid grey", {
  close_all()
  local_device(64, 64)
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), color = "white", alpha = 0.5,
            lit = FALSE)
  expect_true(rgl.scene()$shapes$translucent)
  img <- snapshot_pixels("half-white")
  expect_gt(sum(colour_mask(img, c(128, 128, 128), tol = 2)), 0.3 * 64 * 64)
  expect_identical(sum(colour_mask(img, c(255, 255, 255), tol = 10)), 0L)
})

test_that("flat shading shows only the last vertex colour (OpenGL's, as RGL) while smooth blends", {
  close_all()
  local_device(64, 64)
  rgl.triangles(tri_x, tri_y, tri_z, color = c("red", "green", "blue"), lit = FALSE,
                smooth = FALSE)
  flat <- snapshot_pixels("flat")
  blue <- sum(colour_mask(flat, c(0, 0, 255), tol = 0))
  expect_identical(blue + sum(colour_mask(flat, c(0, 0, 0), tol = 0)), 64L * 64L)
  expect_gt(blue, 500)
  rgl.clear()
  rgl.triangles(tri_x, tri_y, tri_z, color = c("red", "green", "blue"), lit = FALSE)
  smooth <- snapshot_pixels("smooth")
  # Near each corner its own colour dominates; in the middle all three mix.
  lit_px <- !colour_mask(smooth, c(0, 0, 0), tol = 0)
  expect_gt(sum(lit_px), 500)
  dominant <- apply(smooth, c(1, 2), which.max)[lit_px]
  expect_true(all(1:3 %in% dominant))
  mixed <- smooth[, , 1] > 40 & smooth[, , 2] > 40 & smooth[, , 3] > 40
  expect_gt(sum(mixed), 20)
})

test_that("a quad seen from behind is filled, outlined or invisible for back = fill/line/cull", {
  close_all()
  local_device(64, 64)
  # Clockwise as seen from the viewer: its back side faces us.
  qx <- c(-1, -1, 1, 1)
  qy <- c(-1, 1, 1, -1)
  qz <- rep(0, 4)
  counts <- sapply(c("fill", "line", "point", "cull"), function(b) {
    rgl.clear()
    rgl.quads(qx, qy, qz, color = "white", lit = FALSE, front = "cull", back = b)
    img <- snapshot_pixels(paste0("back-", b))
    c(all = count_not(img), centre = as.numeric(img[32, 32, 1] > 128))
  })
  expect_gt(counts["all", "fill"], 0.3 * 64 * 64)
  expect_identical(counts["centre", "fill"], 1)
  # An outline: far fewer pixels than the filled face, none in the middle.
  expect_gt(counts["all", "line"], 100)
  expect_lt(counts["all", "line"], counts["all", "fill"] / 4)
  expect_identical(counts["centre", "line"], 0)
  expect_identical(counts["all", "point"], 4)  # the four corners
  expect_identical(counts["all", "cull"], 0)
})

test_that("one-sided outlines honour culling: front = line shows only front faces", {
  close_all()
  local_device(64, 64)
  qx <- c(-1, -1, 1, 1)
  qy <- c(-1, 1, 1, -1)
  # Seen from behind: the filled back shows, not the front's outline over it.
  rgl.quads(qx, qy, rep(0, 4), color = "white", lit = FALSE, front = "line", back = "fill")
  behind <- snapshot_pixels("front-line-behind")
  rgl.clear()
  rgl.quads(qx, qy, rep(0, 4), color = "white", lit = FALSE, back = "fill")
  expect_identical(behind, snapshot_pixels("fill-behind"), ignore_attr = TRUE)
  # Turned towards us, only the outline is drawn.
  rgl.clear()
  rgl.quads(rev(qx), rev(qy), rep(0, 4), color = "white", lit = FALSE, front = "line",
            back = "fill")
  ahead <- snapshot_pixels("front-line-ahead")
  expect_lt(count_not(ahead), count_not(behind) / 4)
  expect_identical(ahead[32, 32, ], c(0, 0, 0))
})

test_that("one-sided outlines of lit, flat-coloured faces keep their cell data", {
  close_all()
  local_device(64, 64)
  s <- sphere_quads(12)
  n <- length(s$x)
  rgl.quads(s$x, s$y, s$z, color = rep(c("red", "red", "red", "red", "blue", "blue", "blue",
                                         "blue"), length.out = n),
            smooth = FALSE, front = "line", back = "fill")
  img <- snapshot_pixels("sphere-outline")
  expect_gt(count_not(img), 300)
  # Red and blue outlines, lit, and between them the inside of the far half.
  expect_gt(sum(img[, , 1] > 60 & img[, , 3] < 30), 20)
  expect_gt(sum(img[, , 3] > 60 & img[, , 1] < 30), 20)
  rgl.viewpoint(theta = 37, phi = 50)  # a new view culls other faces
  turned <- snapshot_pixels("sphere-outline-turned")
  expect_gt(count_not(turned), 300)
  expect_gt(mean(abs(turned - img)), 1)
  rgl.viewpoint()
  rgl.clear()
  rgl.quads(s$x, s$y, s$z, color = rep(c("red", "red", "red", "red", "blue", "blue", "blue",
                                         "blue"), length.out = n), smooth = FALSE)
  expect_gt(mean(abs(snapshot_pixels("sphere-filled") - img)), 5)
})

test_that("recycled colours colour the points in turn", {
  close_all()
  local_device(96, 32)
  rgl.points(c(-3, -1, 1, 3), rep(0, 4), rep(0, 4), color = c("red", "blue"), size = 5,
             lit = FALSE)
  img <- snapshot_pixels("recycled")
  red <- centre_of(img, c(255, 0, 0))
  blue <- centre_of(img, c(0, 0, 255))
  expect_identical(sum(colour_mask(img, c(255, 0, 0))), 50L)   # two 5 x 5 points
  expect_identical(sum(colour_mask(img, c(0, 0, 255))), 50L)
  # Red at x = -3 and 1, blue at -1 and 3: the mean red lies left of blue.
  expect_lt(red[["x"]], blue[["x"]])
})

test_that("a segment of size 3 is visible, three pixels thick", {
  close_all()
  local_device(64, 64)
  rgl.lines(c(-1, 1), c(0, 0), c(0, 0), color = "yellow", size = 3, lit = FALSE)
  img <- snapshot_pixels("thick-line")
  yellow <- colour_mask(img, c(255, 255, 0))
  expect_gt(sum(yellow), 100)
  expect_identical(sum(yellow[, 32]), 3L)
  rgl.clear()
  rgl.lines(c(-1, 1), c(0, 0), c(0, 0), color = "yellow", size = 1, lit = FALSE)
  expect_identical(sum(colour_mask(snapshot_pixels("thin-line"), c(255, 255, 0))[, 32]), 1L)
})

test_that("consecutive pairs of vertices are separate segments", {
  close_all()
  local_device(64, 64)
  rgl.lines(c(-1, -0.2, 0.2, 1), rep(0, 4), rep(0, 4), color = "white", lit = FALSE)
  img <- snapshot_pixels("two-segments")
  expect_identical(rgl.scene()$shapes$primitives, 2)
  row <- which.max(rowSums(colour_mask(img, c(255, 255, 255))))
  expect_false(colour_mask(img, c(255, 255, 255))[row, 32])  # the gap between them
})

test_that("data far from the origin keeps distinct points (double precision)", {
  close_all()
  local_device(256, 32)
  columns <- function(offset) {
    rgl.clear()
    rgl.points(offset + (0:10) * 1e-3, rep(offset, 11), rep(offset, 11), color = "white",
               lit = FALSE)
    which(colSums(colour_mask(snapshot_pixels("offset"), c(255, 255, 255))) > 0)
  }
  at0 <- columns(0)
  expect_length(at0, 11)
  expect_lte(max(abs(columns(1e9) - at0)), 1)
  expect_lte(max(abs(columns(1e12) - at0)), 1)
})
