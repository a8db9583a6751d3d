# Reference values for tests/testthat/test-classic-device.R from classic rgl
# (rgl 1.0.1, Debian r-cran-rgl). Run in its own process, never together with
# rglvtk:   xvfb-run -a Rscript tools/rgl-reference-projection.R
# rgl's zoom z corresponds to rglvtk's (1 / z - 1) / 9; rgl's view3d() with
# polar angles and no userMatrix sets the same camera as rgl.viewpoint().
options(rgl.useNULL = FALSE)
library(rgl)
pts <- cbind(c(-1, 2, 0.3, 1.7, -0.2), c(0, 1, 0.25, 0.9, 0.6), c(-0.5, 0.5, 0.1, -0.4, 0.3))
cases <- list(
  list(w = 256, h = 192, theta = 30, phi = 20, fov = 60, zoom = 1),
  list(w = 160, h = 200, theta = -50, phi = 40, fov = 45, zoom = 1),
  list(w = 240, h = 180, theta = 120, phi = 10, fov = 0, zoom = 1))
for (cs in cases) {
  open3d(windowRect = c(0, 0, cs$w, cs$h))
  stopifnot(all(par3d("viewport") == c(0, 0, cs$w, cs$h)))
  view3d(cs$theta, cs$phi, fov = cs$fov, zoom = cs$zoom)
  points3d(pts)
  cat(deparse(unlist(cs)), "\n")
  cat("u2w:", deparse(signif(rgl.user2window(pts), 9)), "\n")
  cat("w2u:", deparse(signif(rgl.window2user(c(0.25, 0.5, 0.8), c(0.3, 0.5, 0.9),
                                             c(0, 0.5, 0.99)), 9)), "\n")
  close3d()
}
