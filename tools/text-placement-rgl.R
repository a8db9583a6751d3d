# rgl 1.0.1's label placement for tests/testthat/test-text-placement.R: the rows and
# columns of the ink of "xnxnxn" at cex 1 to 3 and adj c(0, 0) and c(0, 1).
# Runs rgl (never rglvtk): xvfb-run -a Rscript tools/text-placement-rgl.R
options(rgl.useNULL = FALSE); library(rgl)
open3d(); par3d(windowRect = c(0, 0, 256, 256))
view3d(userMatrix = diag(4), fov = 0)
for (cx in c(1, 2, 3)) for (a in c(0, 1)) {
  clear3d()
  points3d(c(-1, 1), c(-1, 1), 0, size = 1, color = "white")
  points3d(0, 0, 0, size = 1, color = "red")
  text3d(0, 0, 0, "xnxnxn", adj = c(0, a), cex = cx)
  f <- tempfile(fileext = ".png"); rgl.snapshot(f)
  img <- png::readPNG(f)[, , 1:3] * 255
  red <- which(img[, , 1] > 200 & img[, , 2] < 50, arr.ind = TRUE)
  ink <- which(img[, , 1] < 100 & img[, , 2] < 100 & img[, , 3] < 100, arr.ind = TRUE)
  cat("cex", cx, "adj", a, "anchor row", red[1, 1], "ink rows", range(ink[, 1]),
      "cols", range(ink[, 2]), "anchor col", red[1, 2], "\n")
}
for (k in 1:3) {
  clear3d()
  points3d(c(-1, 1), c(-1, 1), 0, size = 1, color = "white")
  if (k == 1) text3d(0, 0, 0, "xnxnxn", adj = c(1, 0))
  if (k == 2) text3d(0, 0, 0, "xnxnxn", pos = 4, offset = 2)
  if (k == 3) text3d(0, 0, 0, "xnxnxn", pos = 2, offset = 1)
  f <- tempfile(fileext = ".png"); rgl.snapshot(f)
  img <- png::readPNG(f)[, , 1:3] * 255
  ink <- which(img[, , 1] < 100 & img[, , 2] < 100 & img[, , 3] < 100, arr.ind = TRUE)
  cat(c("adj c(1, 0)", "pos 4 offset 2", "pos 2 offset 1")[k], "ink rows", range(ink[, 1]),
      "cols", range(ink[, 2]), "\n")
}
