# Labels drawn in batches (issue 22): many labels add, render and go away in
# linear time, wide labels are tiled across the atlas, and a label's length
# is bounded.

test_that("labels of one call keep their own colours and positions", {
  close_all()
  local_device(160, 80)
  rgl.bg(color = "black")
  rgl.points(c(-1, 1), c(-0.5, 0.5), c(0, 0), color = "black", lit = FALSE)  # frames the view
  rgl.viewpoint(phi = 0)
  rgl.texts(c(-0.6, 0.6), c(0, 0), c(0, 0), c("MM", "MM"), color = c("red", "green"))
  img <- snapshot_pixels("labels-colours")
  red <- colour_mask(img, c(255, 0, 0), tol = 60)
  green <- colour_mask(img, c(0, 255, 0), tol = 60)
  expect_gt(sum(red), 10)
  expect_gt(sum(green), 10)
  expect_lt(max(col(red)[red]), min(col(green)[green]))  # red left of green
})

test_that("a label wider than an atlas page is drawn whole across the window", {
  close_all()
  local_device(256, 40)
  rgl.bg(color = "black")
  rgl.points(c(-1, 1), c(0, 0), c(0, 0), color = "black", lit = FALSE)
  rgl.viewpoint(phi = 0)
  # About 5000 pixels wide: tiles of at most 2047 pixels side by side, the
  # seams among the 256 pixels seen around the centre.
  rgl.texts(0, 0, 0, strrep("M", 400), color = "white")
  img <- snapshot_pixels("labels-wide")
  lit <- colSums(img[, , 1] > 120) > 0
  # M after M: no run of dark columns as wide as a glyph.
  runs <- rle(lit)
  expect_lt(max(c(0, runs$lengths[!runs$values])), 8)
  expect_gt(mean(lit), 0.6)
})

test_that("1e4 labels add, render and go away fast, each label one quad of one prop", {
  close_all()
  local_device(128, 128)
  n <- 1e4
  set.seed(3)
  add <- system.time(rgl.texts(runif(n), runif(n), runif(n), as.character(seq_len(n))))
  shot <- system.time(img <- snapshot_pixels("labels-many"))
  expect_gt(mean(img[, , 1] > 120), 0.2)
  expect_identical(rgl.scene()$shapes$primitives, n)
  pop <- system.time(rgl.pop())
  expect_identical(nrow(rgl.ids()), 0L)
  # A VTK text actor per label took 1.3 s, 3.8 s and 11 s here.
  expect_lt(add[["elapsed"]], 5)
  expect_lt(shot[["elapsed"]], 10)
  expect_lt(pop[["elapsed"]], 1)
})

test_that("a label holds at most 10,000 characters, bbox labels too", {
  close_all()
  local_device(64, 64)
  expect_error(rgl.texts(0, 0, 0, c("a", strrep("x", 10001))),
               "'text' has a label of 10001 characters \\(label 2\\); at most 10000")
  expect_error(rgl.texts(0, 0, 0, strrep("\u03b1", 1e7)), "'text' has a label of 10000000")
  expect_identical(nrow(rgl.ids()), 0L)
  expect_silent(rgl.texts(0, 0, 0, strrep("\u03b1", 10000)))
  expect_silent(snapshot_pixels("labels-longest"))
  expect_error(rgl.bbox(xat = 1:2, xlab = c("a", strrep("y", 20000))),
               "'xlab' has a label of 20000 characters \\(label 2\\)")
  expect_error(rgl.bbox(zat = 1, zlab = strrep("y", 10001)), "'zlab'")
})

test_that("bbox labels move with the view and keep their text", {
  close_all()
  local_device(128, 128)
  rgl.bg(color = "black")
  rgl.points(c(0, 1), c(0, 1), c(0, 1), color = "black", lit = FALSE)
  rgl.bbox(color = c("black", "white"), xat = c(0.2, 0.8), xlab = c("AA", "BB"),
           yat = 0.5, ylab = "C", zat = 0.5, zlab = "D")
  front <- snapshot_pixels("labels-bbox-front")
  rgl.viewpoint(theta = 90)
  side <- snapshot_pixels("labels-bbox-side")
  expect_gt(sum(front[, , 1] > 120), 20)
  expect_gt(sum(side[, , 1] > 120), 20)
  expect_false(identical(front, side))
})

test_that("labels composed from cached glyphs look as VTK's text renderer draws them", {
  # The same labels both ways: rglvtk composes them from glyphs FreeType
  # renders once (vtk/GlyphLayout), VTK renders each string whole.
  draw <- function(via_freetype) {
    rglvtk:::rglvtk_test_label_glyphs(via_freetype)
    withr::defer(rglvtk:::rglvtk_test_label_glyphs(TRUE))
    local_device(200, 200)
    rgl.bg(color = "white")
    text3d(0, 0, 0, "Hello, World! AVAWAY", color = "black")
    text3d(0, 1, 0, "\u03b1\u03b2\u03b3 \u00e9t\u00e9 ffi 1234567890", family = "serif",
           adj = c(0, 0), color = "black")
    text3d(0, -1, 0, "mono 123", family = "mono", font = 2, adj = c(1, 1), color = "black")
    text3d(1, 0.5, 0, "italic Tg", font = 3, pos = 4, cex = 1.5, color = "black")
    text3d(-1, -0.5, 0, "  two  spaces", pos = 2, color = "black")
    snapshot_pixels(if (via_freetype) "glyphs" else "vtk")[, , 1] / 255
  }
  glyphs <- draw(TRUE)
  vtk <- draw(FALSE)
  ink <- vtk < 0.5
  expect_gt(sum(ink), 500)
  # The same ink in the same places, to within antialiasing: no shift of a
  # pixel (a shift moves thousands of edge pixels), few pixels differing.
  expect_lt(mean(abs(glyphs - vtk)), 0.002)
  expect_lt(sum(abs(glyphs - vtk) > 0.5) / sum(ink), 0.01)
})
