# Where labels sit against their anchors, as rgl 1.0.1 places FreeType text: the baseline
# adj[2] of the font's ascender below the anchor, the text adj[1] of its width to the left.
# The rows are rgl's, measured with tools/text-placement-rgl.R (rgl under xvfb-run) for
# the same scene; fonts differ (rgl's FreeSans, rglvtk's DejaVu Sans), so the x-height
# rows above the baseline may differ by a pixel or two, the baseline must not.

ink_rows <- function(cex, adj) {
  open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
  on.exit(close3d())
  view3d(userMatrix = diag(4), fov = 0)
  points3d(c(-1, 1), c(-1, 1), 0, size = 1, color = "white")
  text3d(0, 0, 0, "xnxnxn", adj = adj, cex = cex)
  img <- png::readPNG(snapshot3d())[, , 1:3] * 255
  ink <- which(img[, , 1] < 100 & img[, , 2] < 100 & img[, , 3] < 100, arr.ind = TRUE)
  c(range(ink[, 1]), range(ink[, 2]))
}

# rgl 1.0.1: c(first row, last row, first column, last column) of the ink.
rgl_rows <- list(
  "1 0" = c(121, 128, 130, 177), "1 1" = c(134, 141, 130, 177),
  "2 0" = c(112, 128, 130, 226), "2 1" = c(138, 154, 130, 226),
  "3 0" = c(103, 128, 130, 251), "3 1" = c(142, 167, 130, 251))

test_that("a label's baseline sits at the anchor for adj = c(0, 0), as rgl's", {
  for (cex in 1:3) {
    got <- ink_rows(cex, c(0, 0))
    want <- rgl_rows[[paste(cex, 0)]]
    expect_equal(got[2], want[2], info = paste("cex", cex))
    expect_lte(abs(got[1] - want[1]), 1)
    expect_lte(abs(got[3] - want[3]), 1)
  }
})

test_that("adj[2] = 1 moves it down by the ascender, within 2 pixels of rgl's", {
  for (cex in 1:3) {
    got <- ink_rows(cex, c(0, 1))
    want <- rgl_rows[[paste(cex, 1)]]
    expect_lte(abs(got[2] - want[2]), 2)
    expect_lte(abs(got[3] - want[3]), 1)
  }
})

test_that("adj[1] = 1 ends the text at the anchor; pos = 2 and 4 are offsets of an m", {
  ink_cols <- function(...) {
    open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
    on.exit(close3d())
    view3d(userMatrix = diag(4), fov = 0)
    points3d(c(-1, 1), c(-1, 1), 0, size = 1, color = "white")
    text3d(0, 0, 0, "xnxnxn", ...)
    img <- png::readPNG(snapshot3d())[, , 1:3] * 255
    ink <- which(img[, , 1] < 100 & img[, , 2] < 100 & img[, , 3] < 100, arr.ind = TRUE)
    c(range(ink[, 1]), range(ink[, 2]))
  }
  # rgl 1.0.1 (tools/text-placement-rgl.R): the ink's rows and columns.
  expect_lte(abs(ink_cols(adj = c(1, 0))[4] - 126), 2)
  right <- ink_cols(pos = 4, offset = 2)
  expect_lte(abs(right[3] - 157), 3)        # two widths of an m right of the anchor
  expect_lte(abs(right[2] - 134), 1)        # centred on the ascender, as rgl
  left <- ink_cols(pos = 2, offset = 1)
  expect_lte(abs(left[4] - 113), 2)
})
