# Large sets of one-pixel points draw only the points that can show
# (src/vtk/PointCulling.h). (Opaque points store their depth whatever their
# depth_mask, as in rgl 1.0.1, so depth_mask = FALSE alone does not stop it.) The frame must be the same, pixel for pixel, as
# with every point drawn (RGLVTK_POINT_CULLING=0), and the culling must have
# happened where the scene allows it, and not where it would change the frame.

culling_counts <- function() rglvtk:::rglvtk_point_culling()

# The current device's frame with every point drawn and culled, and whether
# the culled render culled a draw.
render_both_ways <- function(name) {
  withr::local_envvar(RGLVTK_POINT_CULLING = "0")
  rglvtk:::rglvtk_render_now()
  all_points <- snapshot_pixels(paste0(name, "-all"))
  Sys.setenv(RGLVTK_POINT_CULLING = "1")
  before <- culling_counts()
  rglvtk:::rglvtk_render_now()
  culled <- snapshot_pixels(paste0(name, "-culled"))
  after <- culling_counts()
  list(all = all_points, culled = culled, draws = after[["draws"]] - before[["draws"]],
       kept = (after[["kept"]] - before[["kept"]]) / max(1, after[["points"]] - before[["points"]]))
}

expect_same_frame <- function(res) {
  differing <- sum(apply(res$all != res$culled, 1:2, any))
  expect_identical(differing, 0L, label = sprintf("pixels that differ (%s, %s)",
                                                  attr(res$all, "file"), attr(res$culled, "file")))
}

cloud <- function(n = 2e5, seed = 3) {
  set.seed(seed)
  list(x = rnorm(n), y = rnorm(n), z = rnorm(n))
}

test_that("a large cloud of points is culled, and its frame is the one every point draws", {
  local_device(256, 256)
  p <- cloud()
  rgl.points(p$x, p$y, p$z, color = "blue")
  for (view in list(c(0, 15, 60), c(40, 30, 30), c(200, -70, 0), c(90, 89, 10))) {
    rgl.viewpoint(theta = view[1], phi = view[2], fov = view[3])
    res <- render_both_ways("cloud")
    expect_same_frame(res)
    expect_equal(res$draws, 1)
    expect_lt(res$kept, 0.5)
  }
})

test_that("culled points keep their colours, ties and depth against other shapes", {
  local_device(256, 256)
  p <- cloud()
  # Every point twice at one place in two colours: the GL keeps the one
  # drawn last (LEQUAL), so ties must reach it.
  rgl.points(rep(p$x[1:1e5], 2), rep(p$y[1:1e5], 2), rep(p$z[1:1e5], 2),
             color = rep(c("red", "darkgreen"), each = 1e5))
  rgl.points(p$x, p$y, p$z, color = rainbow(2e5))
  g <- seq(-3, 3, length.out = 20)
  rgl.surface(g, g, outer(g, g, function(a, b) 0.3 * a * b), color = "orange")
  rgl.surface(g, g, outer(g, g, function(a, b) 0.5 - 0.1 * a), color = "grey", alpha = 0.5)
  rgl.bg(color = "white", fogtype = "linear")
  for (view in list(c(30, 20, 60), c(120, 10, 0))) {
    rgl.viewpoint(theta = view[1], phi = view[2], fov = view[3], zoom = 1 / 6.4)
    res <- render_both_ways("colours")
    expect_same_frame(res)
    expect_equal(res$draws, 2)
  }
})

test_that("points far from the origin, zoomed in and in subscenes are culled exactly", {
  local_device(256, 256)
  p <- cloud(1.5e5)
  rgl.points(1e9 + p$x, -2e9 + p$y, 1e9 + p$z, color = heat.colors(1.5e5))
  res <- render_both_ways("offset")
  expect_same_frame(res)
  expect_equal(res$draws, 1)

  close_all()
  open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
  mfrow3d(1, 2, sharedMouse = TRUE)
  points3d(p$x, p$y, p$z, col = "purple", size = 1)
  next3d()
  points3d(p$x, p$y, p$z, col = "darkgreen", size = 1)
  view3d(theta = 70, phi = 0, fov = 0)
  res <- render_both_ways("subscenes")
  expect_same_frame(res)
  expect_equal(res$draws, 2)
  close3d()
})

test_that("points whose frame culling could change are drawn whole", {
  local_device(256, 256)
  p <- cloud(1e5)
  scenes <- list(
    translucent = function() rgl.points(p$x, p$y, p$z, color = "blue", alpha = 0.5),
    wide = function() rgl.points(p$x, p$y, p$z, color = "blue", size = 3),
    no_depth_test = function() points3d(p$x, p$y, p$z, col = rainbow(1e5), size = 1,
                                        depth_test = "always"),
    clipped = function() {
      points3d(p$x, p$y, p$z, col = "blue", size = 1)
      clipplanes3d(1, 1, 0, 0.5)
    },
    few = function() rgl.points(p$x[1:5e4], p$y[1:5e4], p$z[1:5e4], color = "blue"))
  for (name in names(scenes)) {
    clear3d()
    scenes[[name]]()
    res <- render_both_ways(name)
    expect_same_frame(res)
    expect_equal(res$draws, 0, label = paste("culled draws of", name))
  }
})

test_that("a supersampled snapshot of culled points is the one of every point", {
  local_device(128, 128)
  p <- cloud(1.5e5)
  rgl.points(p$x, p$y, p$z, color = rainbow(1.5e5))
  rgl.quality(antialias = "ssaa")
  shot <- function(cull) {
    withr::local_envvar(RGLVTK_POINT_CULLING = if (cull) "1" else "0")
    snapshot_pixels(if (cull) "ssaa-culled" else "ssaa-all")
  }
  before <- culling_counts()
  res <- list(culled = shot(TRUE), all = shot(FALSE))
  expect_gt(culling_counts()[["draws"]], before[["draws"]])
  expect_same_frame(res)
})

test_that("a view of more than 4 pixels a point draws every point (the depth table would cost more)", {
  local_device(700, 700)
  p <- cloud(1e5)
  rgl.points(p$x, p$y, p$z, color = "blue")
  res <- render_both_ways("sparse")
  expect_same_frame(res)
  expect_equal(res$draws, 0)
})
