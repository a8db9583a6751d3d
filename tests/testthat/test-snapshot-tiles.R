# Supersampled snapshots render their large frame in tiles (src/device/
# SnapshotTiles.h). The internal option rglvtk.snapshot.tile sets the tiles'
# side (default 1024): forced small here, the tiled picture must match the
# untiled one pixel for pixel, seams included.

# The same scene snapshotted untiled (its 3x frame fits one default tile)
# and in tiles of `side` pixels; the pictures and the tile counts.
tiled_and_untiled <- function(name, side) {
  untiled <- snapshot_pixels(paste0(name, "-untiled"))
  untiled_tiles <- rgl.scene()$pipeline$snapshot.tiles
  tiled <- withr::with_options(list(rglvtk.snapshot.tile = side),
                               snapshot_pixels(paste0(name, "-tiled")))
  list(untiled = untiled, tiled = tiled, untiled_tiles = untiled_tiles,
       tiles = rgl.scene()$pipeline$snapshot.tiles)
}

# Differences in 0..255: the largest, the mean, the share of channel values
# off by more than 2, and the largest share of such pixels in one row or
# column: a seam between tiles is a row or column that differs all along
# (tiles without their margins for wide points and lines: 0.48).
picture_difference <- function(a, b) {
  d <- abs(a - b)
  off <- apply(d, 1:2, max) > 2
  list(max = max(d), mean = mean(d), share = mean(d > 2),
       worst_line = max(rowMeans(off), colMeans(off)))
}

expect_same_picture <- function(p, what) {
  diff <- picture_difference(p$untiled, p$tiled)
  info <- sprintf("%s: max %.0f, mean %.4f, share %.5f, worst row/column %.3f; untiled %s, tiled %s",
                  what, diff$max, diff$mean, diff$share, diff$worst_line,
                  attr(p$untiled, "file"), attr(p$tiled, "file"))
  # Measured: a few pixels where a triangle's or a wide line's edge falls
  # the other way by a float's rounding or the rasterizer's snapping of a
  # line clipped at a tile's edge (one or two large pixels of the 3 x 3
  # block: 28 or 57 levels); max 29 and 34, mean 0.003 and 0.0007.
  expect_lte(diff$max, 60, label = info)
  expect_lt(diff$mean, 0.02, label = info)
  expect_lt(diff$share, 2e-4, label = info)
  expect_lt(diff$worst_line, 0.05, label = info)
  invisible(diff)
}

test_that("tiles match the untiled frame: labels, wide points and lines, sprites, bbox, two subscenes", {
  local_device(300, 200)
  rgl.quality(antialias = "ssaa", ssaa = 3)
  bg3d("lightyellow")
  mfrow3d(1, 2, sharedMouse = FALSE)
  set.seed(3)
  x <- rnorm(40); y <- rnorm(40); z <- rnorm(40)
  points3d(x, y, z, size = 5, col = "blue")
  segments3d(c(-2.2, 2.1, -2.3, 2.2), c(-2.1, 2.2, 2.1, -2.2), c(0.3, -0.2, 0.1, 0.2),
             lwd = 4, col = "red")
  text3d(x[1:8], y[1:8] + 0.2, z[1:8], texts = paste0("label", 1:8), col = "black")
  # 3D sprites of a fixed size in pixels (27 a unit of radius, times 3).
  cube <- shade3d(cube3d(color = "darkgreen"))
  sprites3d(x[20:26], y[20:26], z[20:26], shapes = cube, radius = 0.3, fixedSize = TRUE)
  bbox3d(color = c("grey40", "black"), alpha = 0.2, emission = "grey60")
  next3d()
  view3d(30, 20, fov = 0)  # orthographic
  sprites3d(x[1:12], y[1:12], z[1:12], radius = 0.8, col = "darkgreen", lit = FALSE)
  points3d(x + 0.05, y, z, size = 5, col = "purple")
  segments3d(c(-2, 2), c(0.5, -0.5), c(0, 0), lwd = 6, col = "orange")
  bbox3d(color = "darkblue", front = "lines", back = "lines")
  p <- tiled_and_untiled("tiles-subscenes", 128)
  expect_identical(p$untiled_tiles, 1L)
  # 900 x 600 large pixels in tiles of 128 (less the margins): many, and
  # every subscene's viewport spans several.
  expect_gt(p$tiles, 30)
  expect_same_picture(p, "subscenes")
  # What the scene is made of shows in both: the background, blue points,
  # red lines, black labels, green sprites (both kinds).
  img <- p$tiled
  expect_gt(share_of_colour(img, c(255, 255, 224)), 0.2)
  expect_gt(share_of_colour(img, c(0, 0, 255), tol = 10), 0.002)
  expect_gt(share_of_colour(img, c(255, 0, 0), tol = 10), 0.002)
  expect_gt(share_of_colour(img, c(0, 100, 0), tol = 10), 0.003)
  expect_gt(share_of_colour(img[, 1:150, , drop = FALSE], c(0, 100, 0), tol = 40), 0.0005)
  expect_gt(share_of_colour(img, c(0, 0, 0), tol = 30), 0.002)
})

test_that("tiles match the untiled frame: background sphere and image, fog, margin text, a user projection", {
  tex <- tempfile(fileext = ".png")
  stripes <- array(0, c(32, 64, 3))
  stripes[, , 1] <- rep(rep(c(1, 0.2), each = 4), length.out = 64)[col(stripes[, , 1])]
  stripes[, , 3] <- row(stripes[, , 1]) / 32
  png::writePNG(stripes, tex)
  local_device(320, 240)
  rgl.quality(antialias = "ssaa", ssaa = 3)
  # Viewports of unequal widths: their edges fall inside tiles.
  layout3d(matrix(1:3, 1, 3), widths = c(1.3, 1, 0.7), sharedMouse = FALSE)
  bg3d(sphere = TRUE, color = c("skyblue", "orange"), texture = tex, back = "filled",
       fogtype = "linear")
  spheres3d(0, 0, 0, radius = 0.5, col = "red")
  points3d(c(-1, 1), c(-1, 1), c(-1, 1), size = 8, col = "white")
  text3d(0, 0.7, 0, "sphere", col = "white")
  next3d()
  bgplot3d({
    plot(1:10, col = rainbow(10), pch = 19, cex = 2)
    abline(h = 5)
  })
  shade3d(cube3d(color = "green"), alpha = 0.6)  # translucent: depth peeling
  axes3d()
  title3d(main = "flat", xlab = "X")
  mtext3d("margin", edge = "y--", line = 2)
  next3d()
  bg3d("pink", fogtype = "exp2")
  par3d(userProjection = matrix(c(1, 0, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1), 4, 4,
                                byrow = TRUE))
  shade3d(icosahedron3d(color = "navy"))
  lines3d(c(-1.5, 1.5), c(-1, 1), c(0, 0), lwd = 5, col = "black")
  p <- tiled_and_untiled("tiles-backgrounds", 96)
  expect_gt(p$tiles, 50)
  expect_same_picture(p, "backgrounds")
  img <- p$tiled
  # The stripes of the sphere (red, away from the pink and the sky blue),
  # the image's white plot area, the pink background.
  expect_gt(mean(img[, 1:100, 1] > 200 & img[, 1:100, 2] < 80), 0.05)
  expect_gt(share_of_colour(img[, 130:240, , drop = FALSE], c(255, 255, 255)), 0.2)
  expect_gt(share_of_colour(img, c(255, 192, 203), tol = 3), 0.05)
})

test_that("a snapshot's tiles leave the device as it was", {
  local_device(120, 90)
  rgl.quality(antialias = "ssaa", ssaa = 2)
  bg3d("white")
  spheres3d(0, 0, 0, radius = 1, col = "red")
  plain_before <- withr::with_options(list(rglvtk.snapshot.tile = 64), snapshot_pixels("tiles-a"))
  expect_gt(rgl.scene()$pipeline$snapshot.tiles, 4)
  # Not supersampled: the window's own frame, whole, after the tiles.
  rgl.quality(antialias = "none")
  plain <- snapshot_pixels("tiles-plain")
  expect_identical(dim(plain), c(90L, 120L, 3L))
  expect_gt(share_of_colour(plain, c(255, 255, 255)), 0.3)
  expect_gt(mean(plain[, , 1] > 150 & plain[, , 2] < 60), 0.1)
  rgl.quality(antialias = "ssaa", ssaa = 2)
  again <- snapshot_pixels("tiles-b")
  expect_identical(rgl.scene()$pipeline$snapshot.tiles, 1L)
  expect_lte(max(abs(again - plain_before)), 60)
  expect_error(withr::with_options(list(rglvtk.snapshot.tile = 8), rgl.snapshot(tempfile())),
               "rglvtk.snapshot.tile")
})

test_that("tiles cover the large frame once, in whole blocks, with margins inside the frame", {
  check_tiling <- function(width, height, factor, side, margin) {
    t <- rglvtk:::rglvtk_test_snapshot_tiles(width, height, factor, side, margin)
    W <- width * factor
    H <- height * factor
    k <- t$tiles
    # Every large pixel is kept by exactly one tile.
    covered <- matrix(0L, H, W)
    for (i in seq_len(nrow(k))) {
      rows <- k$keepY[i] + seq_len(k$keepHeight[i])
      cols <- k$keepX[i] + seq_len(k$keepWidth[i])
      covered[rows, cols] <- covered[rows, cols] + 1L
    }
    expect_true(all(covered == 1L))
    # Each output pixel's block of factor x factor lies in one tile.
    expect_true(all(c(k$keepX, k$keepY, k$keepWidth, k$keepHeight) %% factor == 0))
    # Kept inside the rendered frame, at least `margin` from an edge that
    # another tile continues.
    fw <- t$frame[1]
    fh <- t$frame[2]
    left <- k$keepX - k$renderX
    right <- k$renderX + fw - (k$keepX + k$keepWidth)
    bottom <- k$keepY - k$renderY
    top <- k$renderY + fh - (k$keepY + k$keepHeight)
    expect_true(all(left >= 0 & right >= 0 & bottom >= 0 & top >= 0))
    if (nrow(k) > 1) {
      expect_true(all(left[k$keepX > 0] >= margin))
      expect_true(all(right[k$keepX + k$keepWidth < W] >= margin))
      expect_true(all(bottom[k$keepY > 0] >= margin))
      expect_true(all(top[k$keepY + k$keepHeight < H] >= margin))
    }
    # At most side x side, unless the margins leave no room for a block.
    if (2 * margin + factor <= side) expect_true(all(t$frame <= side))
    t
  }
  one <- check_tiling(300, 200, 3, 1024, 12)
  expect_identical(nrow(one$tiles), 1L)
  expect_identical(one$frame, c(900L, 600L))
  many <- check_tiling(300, 200, 3, 128, 12)
  expect_identical(nrow(many$tiles), 9L * 6L)  # steps of 102: 9 x 6
  check_tiling(5461, 7, 3, 1024, 5)
  check_tiling(97, 101, 4, 64, 9)
  check_tiling(50, 40, 2, 16, 10)  # margins larger than the tile: tiles grow
})

test_that("the factor is reduced only when the memory cannot hold one tile, with a warning naming 'ssaa'", {
  f <- function(...) rglvtk:::rglvtk_test_supersampling_factor(...)
  # 5462 x 3 = 16386 pixels a side, past the GL's largest frame: still 3x.
  big <- f(3, 5462, 5462, 1024, 8e9)
  expect_identical(big$factor, 3L)
  expect_identical(big$why, "")
  # One 1024^2 tile costs about 37 MB whatever the window.
  small <- f(3, 5462, 5462, 1024, 20e6)
  expect_identical(small$factor, 1L)
  expect_match(small$why, "quality setting 'ssaa' = 3 needs about 3[0-9] MB")
  expect_match(small$why, "not supersampled")
  # A window whose large frame is smaller than a tile needs less.
  reduced <- f(4, 200, 200, 1024, 20e6)
  expect_identical(reduced$factor, 3L)
  expect_match(reduced$why, "supersampled 3x instead")
})

test_that("Ctrl-C between tiles stops a supersampled snapshot, writes nothing and leaves the device working", {
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(2500, 2500, offscreen = TRUE, quality = 'best')",
    "rgl.spheres(0, 0, 0, radius = 1, color = 'red')",
    "rglvtk:::rglvtk_render_now()",
    "f <- tempfile(fileext = '.png')",
    # Small tiles (3481 of them), so that the interrupt comes mid-way.
    "old <- options(rglvtk.snapshot.tile = 128)",
    # What a terminal sends for Ctrl-C, raised from inside the work at the
    # 20th tile: the same step whatever the machine's speed.
    "full <- system.time(rgl.snapshot(tempfile(fileext = '.png')))[['elapsed']]",
    "cat('FULL', full, '\\n')",
    "rglvtk:::rglvtk_test_raise_interrupt_at(20)",
    "t0 <- proc.time()[[3]]",
    "r <- tryCatch({ rgl.snapshot(f); 'finished' },",
    "              interrupt = function(e) 'interrupted')",
    "cat('RESULT', r, 'SECONDS', proc.time()[[3]] - t0, 'FILE', file.exists(f), '\\n')",
    "options(old)",
    "rgl.quality(antialias = 'ssaa', ssaa = 2)",
    "g <- tempfile(fileext = '.png'); rgl.snapshot(g)",
    "img <- png::readPNG(g)",
    "cat('AFTER', dim(img)[1:2], mean(img[, , 1] > 0.5 & img[, , 2] < 0.2), '\\n')"),
    timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "RESULT interrupted", info = res$output)
  expect_match(res$output, "FILE FALSE")
  # Stopped at the 20th of 3481 tiles, not at the end: far sooner than the
  # whole snapshot (both scale with the machine).
  seconds <- as.numeric(sub(".*SECONDS ([0-9.]+).*", "\\1", res$output))
  full <- as.numeric(sub(".*FULL ([0-9.]+).*", "\\1", res$output))
  expect_lt(seconds, full / 2)
  expect_match(res$output, "AFTER 2500 2500")
  red <- as.numeric(sub(".*AFTER 2500 2500 ([0-9.e-]+).*", "\\1", res$output))
  expect_gt(red, 0.05)
})
