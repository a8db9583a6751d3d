# Selection and identification: by projection with the subscene's camera at
# selection time (R/picking.R), checked without a window, then on a shown
# window with synthetic X events (xdotool) on a private X server.

test_that("selectionFunction3d() takes exactly the points projected into the rectangle", {
  close_all()
  open3d(windowRect = c(0, 0, 100, 100), offscreen = TRUE)
  on.exit(close3d())
  par3d(userMatrix = diag(4))
  g <- expand.grid(x = -2:2, y = -2:2)
  points3d(g$x, g$y, 0)
  w <- rgl.user2window(g$x, g$y, 0)
  f <- selectionFunction3d(rgl.projection(), c(0.9, 0.45, 0.45, 0.9))  # corners in any order
  expected <- w[, 1] >= 0.45 & w[, 1] <= 0.9 & w[, 2] >= 0.45 & w[, 2] <= 0.9
  expect_true(any(expected) && !all(expected))
  expect_identical(f(g$x, g$y, rep(0, 25)), expected)
  expect_identical(f(cbind(g$x, g$y, 0)), expected)  # anything xyz.coords() takes
  # Behind the viewer (outside the depth range) is never selected.
  expect_false(selectionFunction3d(rgl.projection(), c(0, 0, 1, 1))(0, 0, 1e6))
  expect_error(selectionFunction3d(rgl.projection(), c(0, 1)), "'region'")
})

test_that("selection finds vertices of spheres, translucent shapes and subscenes by id and index", {
  close_all()
  open3d(windowRect = c(0, 0, 200, 100), offscreen = TRUE)
  on.exit(close3d())
  cells <- mfrow3d(1, 2)
  par3d(userMatrix = diag(4))
  s <- spheres3d(c(-1, 0, 1), 0, 0, radius = 0.3, alpha = 0.4, color = "red")
  next3d()
  par3d(userMatrix = diag(4))
  p <- points3d(c(-1, 1), c(1, -1), 0)
  t <- triangles3d(c(-1, 1, 0), c(-1, -1, 1), c(0, 0, 0), alpha = 0.5)
  proj <- rgl.projection()
  m <- proj$proj %*% proj$model
  verts <- lapply(c(p, t), function(id) rglvtk:::rglvtk_shape_vertices(id))
  expect_identical(dim(verts[[2]]), c(3L, 3L))
  # The right part of the right subscene: its second point and the triangle's second vertex.
  found <- rglvtk:::select_vertices(c(p, t), verts, m, c(0.6, 0), c(1, 1), TRUE, FALSE)
  expect_identical(unname(found), cbind(c(p, t), c(2L, 2L)))
  # No vertex inside: the nearest ones (closest = TRUE), or none. Just right
  # of where (-1, -1, 0) projects, which the point and the triangle share.
  # (In the subscene's own window coordinates: rgl.user2window() adds the
  # subscene's viewport offset, as rgl 1.0.1 does.)
  clip <- m %*% c(-1, -1, 0, 1)
  at <- (clip[1:2] / clip[4] + 1) / 2
  near <- rglvtk:::select_vertices(c(p, t), verts, m, at + 0.01, at + 0.02, TRUE, TRUE)
  expect_identical(unname(near), matrix(c(-1, -1, 0), 1))
  near_ids <- rglvtk:::select_vertices(c(p, t), verts, m, at + 0.01, at + 0.02, TRUE, FALSE)
  expect_identical(unname(near_ids), unname(cbind(t, 1L)))
  none <- rglvtk:::select_vertices(c(p, t), verts, m, at + 0.01, at + 0.02, FALSE, TRUE)
  expect_identical(nrow(none), 0L)
  # The spheres of the left subscene by their centres, with its own camera.
  useSubscene3d(cells[1])
  left <- rgl.projection()
  sv <- rglvtk:::rglvtk_shape_vertices(s)
  hit <- rglvtk:::select_vertices(s, list(sv), left$proj %*% left$model, c(0.4, 0), c(1, 1),
                                  FALSE, FALSE)
  expect_identical(unname(hit[, "index"]), 2:3)
})

test_that("a million points are tested in well under a second", {
  close_all()
  open3d(windowRect = c(0, 0, 100, 100), offscreen = TRUE)
  on.exit(close3d())
  n <- 1e6
  x <- rnorm(n); y <- rnorm(n); z <- rnorm(n)
  id <- points3d(x, y, z)
  f <- selectionFunction3d(rgl.projection(), c(0.4, 0.4, 0.6, 0.6))
  elapsed <- system.time(keep <- f(x, y, z))[["elapsed"]]
  expect_lt(elapsed, 1)  # about 0.04 s and 0.15 s on an idle machine
  expect_true(sum(keep) > 0 && sum(keep) < n)
  proj <- rgl.projection()
  elapsed <- system.time({
    v <- rglvtk:::rglvtk_shape_vertices(id)
    found <- rglvtk:::select_vertices(id, list(v), proj$proj %*% proj$model, c(0.4, 0.4),
                                      c(0.6, 0.6), TRUE, FALSE)
  })[["elapsed"]]
  expect_lt(elapsed, 1)  # about 0.04 s and 0.15 s on an idle machine
  expect_identical(found[, "index"], which(keep))
})

test_that("offscreen devices have no mouse: selection gives NULL, identify3d() nothing", {
  close_all()
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  points3d(1:3, 1:3, 1:3)
  expect_null(rgl.select())
  expect_null(select3d())
  expect_identical(nrow(selectpoints3d()), 0L)
  expect_identical(identify3d(1:3, 1:3, 1:3), integer())
  expect_identical(par3d("mouseMode")[["left"]], "trackball")  # put back
  expect_error(select3d("thumb"), "'button'")
  expect_error(identify3d(1:3, 1:3, 1:3, buttons = "thumb"), "'buttons'")
})

test_that("dragging a rectangle selects exactly the points in it; identify3d() picks the nearest", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  res <- run_r(c(
    "open3d(windowRect = c(0, 0, 300, 300), offscreen = FALSE)",
    "options(rglvtk.select.timeout = 20)",
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    # xdotool in the background, started before the call that waits for it.
    "later <- function(b, from, to) system(sprintf(paste('(sleep 0.5; xdotool mousemove --window %1$s %2$d %3$d',",
    "  'mousedown %6$d mousemove --window %1$s %7$d %8$d mousemove --window %1$s %4$d %5$d mouseup %6$d) &'),",
    "  win, from[1], from[2], to[1], to[2], b, (from[1] + to[1]) %/% 2, (from[2] + to[2]) %/% 2))",
    "click <- function(b, at, delay = 0.5) system(sprintf('(sleep %s; xdotool mousemove --window %s %d %d click %d) &',",
    "  delay, win, at[1], at[2], b))",
    "set.seed(1); x <- runif(40, -1, 1); y <- runif(40, -1, 1); z <- runif(40, -1, 1)",
    "id <- points3d(x, y, z)",
    "w <- rgl.user2window(x, y, z); px <- w[, 1] * 300; py <- (1 - w[, 2]) * 300",
    "inside <- which(px > 60 & px < 190 & py > 80 & py < 220)",
    "later(3, c(20, 20), c(200, 180)); r <- rgl.select('right')",
    "cat('rect', round(r * 300, 3), '\\n')",
    "later(1, c(60, 80), c(190, 220)); f <- select3d()",
    "cat('select3d', identical(which(f(x, y, z)), inside), length(inside), '\\n')",
    "view3d(theta = 30, phi = 10)",
    "cat('fixed region', identical(which(f(x, y, z)), inside), '\\n')",
    "w <- rgl.user2window(x, y, z); px <- w[, 1] * 300; py <- (1 - w[, 2]) * 300",
    "inside <- which(px > 150 & px < 280 & py > 20 & py < 160)",
    "later(3, c(280, 20), c(150, 160)); got <- selectpoints3d(id, value = FALSE, button = 'right')",
    "cat('selectpoints3d', identical(unname(got[, 'index']), inside), all(got[, 'id'] == id), '\\n')",
    "cat('mode back', par3d('mouseMode')[['right']], '\\n')",
    "k <- 7; click(3, round(c(px[k], py[k]) + c(3, -2)))",  # X's button 3: right
    "picked <- identify3d(x, y, z, n = 1, buttons = 'right')",
    "cat('identify3d', picked, 'labels', nrow(ids3d()), '\\n')",
    "click(3, c(0, 0)); click(2, c(5, 5), delay = 1.2)",  # none near, then middle quits
    "cat('none near', length(identify3d(x, y, z, tolerance = 1)), '\\n')",
    "system(sprintf('(sleep 0.5; xdotool mousemove --window %s 100 100 mousedown 1 key Escape mouseup 1) &', win))",
    "cat('escape', is.null(select3d()), '\\n')",
    # While a selection is dragged, rgl's grey rectangle outlines it.
    "system(sprintf(paste('(sleep 0.6; xdotool mousemove --window %1$s 50 60 mousedown 1',",
    "  'mousemove --window %1$s 150 150 mousemove --window %1$s 250 240; sleep 1.5; xdotool mouseup 1) &'), win))",
    "clear3d(); par3d(mouseMode = c(left = 'selecting')); for (i in 1:30) { Sys.sleep(0.05); rgl.cur() }",
    "grey <- which(abs(rgl.pixels('red') - 0.5) < 0.05, arr.ind = TRUE)",
    "cat('band', range(grey[, 1]), range(grey[, 2]), nrow(grey) > 600, '\\n')",
    "Sys.sleep(1.5); for (i in 1:10) { Sys.sleep(0.05); rgl.cur() }",
    "cat('band gone', sum(abs(rgl.pixels('red') - 0.5) < 0.05), '\\n')",
    "cat('alive\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  out <- res$output
  # rgl 1.0.1 gives the same corners for this drag: from the bottom left, in fractions.
  expect_match(out, "rect 20 280 200 120", info = out)
  expect_match(out, "select3d TRUE [1-9]", info = out)
  expect_match(out, "fixed region TRUE", info = out)
  expect_match(out, "selectpoints3d TRUE TRUE", info = out)
  expect_match(out, "mode back zoom", info = out)
  expect_match(out, "identify3d 7 labels 2", info = out)
  expect_match(out, "none near 0", info = out)
  expect_match(out, "escape TRUE", info = out)
  expect_match(out, "band 50 250 60 240 TRUE", info = out)
  expect_match(out, "band gone 0", info = out)
  expect_match(out, "alive", info = out)
})
