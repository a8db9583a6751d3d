# rgl 1.x's decorations: bbox3d() (pretty ticks, rgl's edge rule, expand, draw_front),
# axes3d(), axis3d(), box3d(), title3d() and mtext3d() placement by edge names,
# grid3d(), aspect3d(), decorate3d(), bgplot3d() and legend3d(), the flat textured
# background, and par3d(ignoreExtent = TRUE).

local_deco_device <- function(size = 128, env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, size, size), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

unit_cube <- function() points3d(c(0, 1), c(0, 2), c(0, 3))

test_that("bbox3d()'s pretty ticks are R's pretty() with min.n = 3, inside the box", {
  axis <- list(at = numeric(), lab = character(), unit = 0, len = 5L, pretty = TRUE)
  for (r in list(c(0, 1), c(-1.3, 2.1), c(0, 3), c(-0.108, 3.108), c(1, 16), c(1e6, 1e6 + 7),
                 c(-2e-4, 5e-4), c(3, 3.001))) {
    for (n in c(5L, 10L)) {
      axis$len <- n
      expected <- pretty(r, n, min.n = 3)
      expected <- expected[expected >= r[1] & expected <= r[2]]
      got <- rglvtk:::rglvtk_bbox_ticks(axis, r[1], r[2])
      expect_equal(got$at, expected, tolerance = 1e-9, info = paste(r, collapse = " "))
      expect_equal(got$labels, sprintf("%.4g", expected))
    }
  }
  axis$len <- 0L
  expect_length(rglvtk:::rglvtk_bbox_ticks(axis, 0, 1)$at, 0)
})

test_that("bbox3d() chooses rgl's edges for the default view and reports them", {
  local_deco_device()
  unit_cube()
  id <- bbox3d()
  b <- rgl.scene()$bbox
  expect_equal(b$id, id)
  # Seen from the front, above, rgl's default view: x ticks on the top back edge
  # (corners 7-8) pointing up, y ticks on the top left edge (5-7) pointing up, z
  # ticks on the back right edge (8-4) pointing right (+x).
  expect_equal(b$edges, rbind(c(7L, 8L), c(5L, 7L), c(8L, 4L)))
  expect_equal(b$tickdir, c(3L, 3L, 1L))
  expect_equal(b$marklen, c(1, 2, 3) / 15)
  expect_equal(b$expand, 1.03)
  expect_false(b$draw_front)
  expect_equal(b$ticks, c(6L, 5L, 7L))  # 0..1 by 0.2, 0..2 by 0.5, 0..3 by 0.5
  # Turned half round about z, the edges follow.
  view3d(theta = 180, phi = 70, fov = 30)
  b2 <- rgl.scene()$bbox
  expect_false(identical(b2$edges, b$edges))
  expect_equal(abs(b2$tickdir), c(3L, 3L, 1L))
  # The box is framed with two tick lengths of room per side, as rgl frames it.
  bbox3d(marklen = 5, marklen.rel = FALSE, xat = c(0, 0.5), xlab = c("a", "b"))
  b <- rgl.scene()$bbox
  expect_equal(b$marklen, c(5, 5, 5))
  expect_equal(b$ticks[1], 2L)
})

test_that("bbox3d() draws the back faces, all faces with draw_front", {
  local_deco_device()
  unit_cube()
  quads3d(c(0.2, 0.8, 0.8, 0.2), c(0.2, 0.2, 1.8, 1.8), 1.5, color = "red", lit = FALSE)
  bbox3d(color = c("blue", "black"), lit = FALSE, xlen = 0, ylen = 0, zlen = 0)
  back <- snapshot_pixels("bbox-back")
  bbox3d(color = c("blue", "black"), lit = FALSE, xlen = 0, ylen = 0, zlen = 0,
         draw_front = TRUE)
  all <- snapshot_pixels("bbox-front")
  blue <- function(img) sum(img[, , 3] > 200 & img[, , 1] < 60 & img[, , 2] < 60)
  red <- function(img) sum(img[, , 1] > 200 & img[, , 2] < 60 & img[, , 3] < 60)
  expect_gt(blue(back), 1000)
  expect_gt(red(back), 100)      # the quad in front of the far faces
  expect_equal(red(all), 0)      # hidden behind the near faces
  # Faces as lines (axes3d's style): mostly background.
  axes3d(color = "blue", lit = FALSE, xlen = 0, ylen = 0, zlen = 0)
  lines <- snapshot_pixels("bbox-lines")
  expect_lt(blue(lines), blue(back) / 5)
  expect_gt(red(lines), 100)
})

test_that("bbox3d() errors name the argument and change nothing", {
  local_deco_device()
  unit_cube()
  id <- bbox3d()
  expect_error(bbox3d(expand = 0), "'expand'")
  expect_error(bbox3d(xunit = "nice"), "'xunit'")
  expect_error(bbox3d(yunit = -1), "'yunit'")
  expect_error(bbox3d(draw_front = NA), "'draw_front'")
  expect_error(bbox3d(marklen = 0), "'marklen'")
  expect_error(bbox3d(zlen = 1000), "'zlen'")
  expect_error(bbox3d(color = "nope"), "'color'")
  expect_equal(rgl.scene()$bbox$id, id)
})

test_that("decorations stay out of the bounding box (par3d(ignoreExtent))", {
  local_deco_device()
  unit_cube()
  box <- par3d("bbox")
  axes3d()
  axes3d(c("x", "y+", "z--"))
  box3d()
  title3d("main", "sub", "x", "y", "z")
  mtext3d("legacy", "x", floating = NA, line = 5)
  grid3d(c("x", "y+", "z"))
  expect_equal(par3d("bbox"), box)
  expect_false(par3d("ignoreExtent"))
  # Set by hand, it keeps any shape out; a strut (decorate3d's limits) counts.
  par3d(ignoreExtent = TRUE)
  points3d(10, 10, 10)
  par3d(ignoreExtent = FALSE)
  expect_equal(par3d("bbox"), box)
  decorate3d(xlim = c(-1, 4), axes = FALSE)
  expect_equal(par3d("bbox"), c(-1, 4, 0, 2, 0, 3))
})

test_that("axis3d() puts ticks and labels on the named edge of the widened box", {
  local_deco_device()
  unit_cube()
  ids <- axis3d("x+-", at = c(0, 0.5, 1), labels = c("a", "b", "c"))
  expect_equal(names(ids), c("ticks", "labels"))
  s <- rgl.scene()$shapes
  expect_equal(s$kind[s$id == ids[["ticks"]]], "lines")
  expect_equal(s$primitives[s$id == ids[["ticks"]]], 1 + 3)  # the axis line and 3 ticks
  expect_equal(s$vertices[s$id == ids[["labels"]]], 3)
  ids <- axes3d(c("x", "y", "z"), labels = FALSE, nticks = 3)
  expect_equal(names(ids), c("x.ticks", "y.ticks", "z.ticks"))
  ranges <- rglvtk:::data_ranges()
  expect_equal(ranges$wide[[3]], (c(0, 3) - 1.5) * 1.03 + 1.5)
  expect_equal(rglvtk:::edge_point(rglvtk:::parse_edge("y+-", "edge"), ranges),
               c(ranges$wide[[1]][2], ranges$wide[[2]][1], ranges$wide[[3]][1]))
  expect_error(axis3d("w"), "'edge'")
  expect_error(axis3d("x+-+"), "'edge'")
  expect_error(axes3d(c("x", "q")), "'edges'")
  expect_error(axis3d("x", at = "a"), "'at'")
  before <- rgl.ids()
  expect_error(axis3d("x", at = seq(0, 1, length.out = 1001)), "'at'.*at most 1000")
  expect_equal(rgl.ids(), before)
  ids <- box3d(color = "grey")
  s <- rgl.scene()$shapes
  expect_equal(s$primitives[s$id == ids[["lines"]]], 12)
})

test_that("mtext3d() and title3d() place text by rgl's margin rule", {
  local_deco_device()
  unit_cube()
  bbox3d()
  b <- rgl.scene()$bbox
  mark <- b$marklen
  # Where the model places a label first (the renderer moves it for later views).
  anchor <- function(id) as.vector(rglvtk:::rglvtk_shape_vertices(id))
  # Floating: the x labels' edge is the ticks' (y hi, z hi, ticks along +z):
  # line 4 out along z, level 1 out along y, in the middle of x.
  p <- anchor(mtext3d("a", "x", line = 4, level = 1, floating = TRUE))
  expect_equal(p, c(0.5, 2 + mark[2], 3 + 4 * mark[3]))
  # "x--" floating: the opposite side of both.
  p <- anchor(mtext3d("a", "x--", at = -Inf, line = 2, floating = TRUE))
  expect_equal(p, c(0, 0, -2 * mark[3]))
  # Fixed "x--" (the subtitle): low y, low z, lines down z.
  p <- anchor(mtext3d("a", "x--", line = 2, floating = FALSE))
  expect_equal(p, c(0.5, 0, -2 * mark[3]))
  # Fixed "y--": rgl's table puts its ticks (and lines) along z there, along x elsewhere.
  p <- anchor(mtext3d("a", "y--", at = 1, line = 1, level = 1))
  expect_equal(p, c(-mark[1], 1, -mark[3]))
  p <- anchor(mtext3d("a", "y+-", at = Inf, line = 1, level = 2))
  expect_equal(p, c(1 + mark[1], 2, -2 * mark[3]))
  # text3d() with the margin material is the same text.
  q <- anchor(text3d(Inf, 1, 2, "a", margin = "y+-", floating = FALSE))
  expect_equal(q, p)
  expect_error(text3d(1, NA, 0, "a", margin = "x"), "'y'")
  expect_error(text3d(1, 1, 0, "a", margin = "w"), "'margin'")
  expect_error(material3d(floating = "yes"), "'floating'")
  ids <- title3d("main", "sub", "xl", "yl", "zl")
  expect_equal(names(ids), c("main", "sub", "xlab", "ylab", "zlab"))
  expect_true(all(ids %in% ids3d()$id))
  expect_error(mtext3d("a", "x", floating = "yes"), "'floating'")
  expect_error(mtext3d("a", "x", floating = FALSE, pos = c(0, 0, 0)), "'pos'")
  expect_error(mtext3d("a", "x", line = NA), "'line'")
  expect_error(title3d("a", line = "two"), "'line'")
})

test_that("margin text without a decoration sets up rgl's invisible one", {
  local_deco_device()
  unit_cube()
  mtext3d("label", "z", floating = TRUE)
  b <- rgl.scene()$bbox
  expect_equal(b$ticks, c(0L, 0L, 0L))
  img <- snapshot_pixels("dummy-bbox")
  # Only the points and the label: no faces, no ticks.
  expect_lt(mean(img[, , 1] < 250), 0.02)
  # Legacy floating = NA needs none.
  clear3d()
  unit_cube()
  mtext3d("label", "z", floating = NA)
  expect_null(rgl.scene()$bbox)
})

test_that("grid3d() draws lines at pretty values on the named sides", {
  local_deco_device()
  unit_cube()
  ids <- grid3d("z")
  expect_equal(names(ids), c("x", "y"))
  s <- rgl.scene()$shapes
  n_in <- function(r) sum(pretty(r, 5) >= r[1] & pretty(r, 5) <= r[2])
  expect_equal(s$primitives[s$id == ids[["x"]]], n_in(c(0, 1)))
  expect_equal(s$primitives[s$id == ids[["y"]]], n_in(c(0, 2)))
  ids <- grid3d(c("x+", "y"), n = 2)
  expect_equal(dim(ids), c(2L, 2L))
  ids <- grid3d("y", at = list(x = c(0.25, 0.75), y = c(0, 1, 2)))
  s <- rgl.scene()$shapes
  expect_equal(s$primitives[s$id == ids[["x"]]], 2 * 3)  # two lines on each of 3 planes
  expect_error(grid3d("w"), "'side'")
  expect_error(grid3d("x", lty = 2), "'lty'")
  expect_error(grid3d("x", col = "nope"), "'col'")
})

test_that("aspect3d() sets par3d('scale') as rgl does", {
  local_deco_device()
  unit_cube()
  ext <- c(1, 2, 3)
  old <- aspect3d(1, 1, 0.5)
  expect_equal(old$scale, c(1, 1, 1))
  expect_equal(par3d("scale"), c(1, 1, 0.5) * sqrt(sum(ext^2) / 3) / ext)
  aspect3d(c(2, 1, 1))
  expect_equal(par3d("scale"), c(2, 1, 1) * sqrt(sum(ext^2) / 3) / ext)
  aspect3d(1)
  expect_equal(par3d("scale"), sqrt(sum(ext^2) / 3) / ext)
  aspect3d("is")
  expect_equal(par3d("scale"), c(1, 1, 1))
  expect_error(aspect3d("square"), "'x'")
  expect_error(aspect3d(-1), "'x'")
  expect_error(aspect3d(1, "a", 1), "'y'")
  expect_equal(par3d("scale"), c(1, 1, 1))
})

test_that("decorate3d() adds axes, titles and the aspect, and checks first", {
  local_deco_device()
  unit_cube()
  ids <- decorate3d(main = "M", sub = "S", aspect = TRUE)
  expect_equal(names(ids), c("axes", "main", "sub", "xlab", "ylab", "zlab"))
  expect_true(rgl.scene()$bbox$draw_front)
  expect_false(isTRUE(all.equal(par3d("scale"), c(1, 1, 1))))
  before <- ids3d("all")$id
  expect_error(decorate3d(box = "no"), "'box'")
  expect_error(decorate3d(aspect = "wide"), "'aspect'")
  expect_error(decorate3d(xlim = 1:3), "'xlim'")
  expect_error(decorate3d(tag = c("a", "b")), "'tag'")
  expect_equal(ids3d("all")$id, before)
  ids <- decorate3d(axes = FALSE, xlab = NULL, ylab = NULL, zlab = NULL)
  expect_length(ids, 0)
})

test_that("bgplot3d() shows a png() plot as the flat background", {
  local_deco_device(size = 96)
  spheres3d(0, 0, 0, radius = 0.3, color = "red")
  id <- bgplot3d({
    graphics::par(mar = c(0, 0, 0, 0))
    graphics::plot.new()
    graphics::rect(0, 0.5, 1, 1, col = "blue", border = NA)
    graphics::rect(0, 0, 1, 0.5, col = "green", border = NA)
    42
  })
  expect_equal(attr(id, "value"), 42)
  expect_equal(rgl.scene()$background$id, as.vector(id))
  img <- snapshot_pixels("bgplot3d")
  expect_equal(as.vector(img[5, 5, ]), c(0, 0, 255), tolerance = 3)      # top: blue
  expect_equal(as.vector(img[92, 5, ]), c(0, 255, 0), tolerance = 3)     # bottom: green
  expect_gt(sum(img[, , 1] > 100 & img[, , 2] < 60 & img[, , 3] < 60), 500)  # the sphere
  # An error in the expression is reported; the background is set anyway.
  expect_message(id2 <- bgplot3d(stop("no plot"), bg.color = "grey"), NA)
  expect_s3_class(attr(id2, "value"), "try-error")
  expect_equal(rgl.scene()$background$color, unname(grDevices::col2rgb("grey")[, 1]) / 255)
  expect_error(bgplot3d(plot(1), magnify = 0), "'magnify'")
  expect_error(bgplot3d(plot(1), bg.color = "nope"), "'bg.color'")
})

test_that("legend3d() draws a legend in the background and returns legend()'s value", {
  local_deco_device(size = 96)
  id <- legend3d("center", legend = c("a", "b"), pch = 15, col = c("red", "blue"),
                 bg.color = "yellow")
  value <- attr(id, "value")
  expect_named(value, c("rect", "text"))
  img <- snapshot_pixels("legend3d")
  expect_equal(as.vector(img[3, 3, ]), c(255, 255, 0), tolerance = 3)    # bg.color
  expect_gt(sum(img[, , 1] > 200 & img[, , 2] < 60 & img[, , 3] < 60), 5) # a red symbol
  # The plain background is back with bg3d().
  bg3d("white")
  expect_all_pixels(snapshot_pixels("legend3d-cleared"), c(255, 255, 255))
})

test_that("bgplot3d() and legend3d() leave no file in tempdir(), and the picture stays", {
  local_deco_device(size = 96)
  pngs <- function() list.files(tempdir(), pattern = "\\.png$")
  before <- pngs()
  bgplot3d({
    graphics::par(mar = c(0, 0, 0, 0))
    graphics::plot.new()
    graphics::rect(0, 0, 1, 1, col = "blue", border = NA)
  })
  legend3d("center", legend = "a", pch = 15, col = "red", bg.color = "yellow", sphere = TRUE)
  bgplot3d(stop("no plot"))
  expect_setequal(pngs(), before)
  # The texture is in memory: a new view, a new size and an export draw it without the file.
  legend3d("center", legend = "a", pch = 15, col = "red", bg.color = "yellow")
  par3d(windowRect = c(0, 0, 80, 80), userMatrix = rotationMatrix(0.3, 0, 1, 0))
  img <- snapshot_pixels("legend3d-resized")
  expect_equal(as.vector(img[3, 3, ]), c(255, 255, 0), tolerance = 3)
  expect_setequal(pngs(), before)
})

test_that("axis labels float by the ticks when the data are in a clip region", {
  # plot3d(forceClipregion = TRUE) puts the data in a child subscene; the labels, in
  # the root, must still stand by the box the root decorates, as without it.
  picture <- function(force) {
    id <- open3d(windowRect = c(0, 0, 160, 160), offscreen = TRUE)
    on.exit(close3d(id))
    set.seed(3)
    plot3d(rnorm(20), rnorm(20), rnorm(20), col = "red", forceClipregion = force)
    snapshot_pixels(sprintf("clipregion-labels-%s", force))
  }
  plain <- picture(FALSE)
  clipped <- picture(TRUE)
  expect_lt(mean(abs(plain - clipped)), 0.05)
  expect_lt(sum(rowSums(abs(plain - clipped), dims = 2) > 30), 10)
})
