# Memory of supersampled snapshots, measured in a subprocess (RSS from
# /proc/self/status). The large frame is rendered in tiles of at most
# 1024 x 1024 (src/device/SnapshotTiles.h): while a snapshot renders, the
# process grows by about the PNG's own pixels (3 bytes each) and one tile,
# whatever the factor, and the memory is handed back when the snapshot ends
# and when the device closes.

# Growth (MB) at the snapshot's peak, after it and after rgl.close() for an
# n x n window supersampled 3x, over a process whose GL is already loaded.
snapshot_memory <- function(n, timeout) {
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rss <- function(k) as.numeric(sub('[^0-9]*([0-9]+).*', '\\\\1',",
    "  grep(paste0('^', k, ':'), readLines('/proc/self/status'), value = TRUE))) * 1024",
    "reset_peak <- function() cat('5', file = sprintf('/proc/%d/clear_refs', Sys.getpid()))",
    # GL and VTK libraries loaded and warmed once, so the baseline holds them.
    "rgl.open(64, 64, offscreen = TRUE); rgl.snapshot(tempfile(fileext = '.png')); rgl.close()",
    "invisible(gc()); base <- rss('VmRSS')",
    sprintf("rgl.open(%d, %d, offscreen = TRUE, quality = 'best')", n, n),
    "rgl.spheres(0, 0, 0, radius = 1, color = 'red')",
    "rgl.texts(0, 0, 1.2, 'label')",
    "f <- tempfile(fileext = '.png')",
    # The window's own frame (and shaders) exist before the measure starts.
    "rglvtk:::rglvtk_render_now(); invisible(gc())",
    "before <- rss('VmRSS'); reset_peak()",
    "seconds <- system.time(rgl.snapshot(f))[['elapsed']]",
    "peak <- rss('VmHWM'); after_snapshot <- rss('VmRSS')",
    "tiles <- rgl.scene()$pipeline$snapshot.tiles",
    "rgl.close(); invisible(gc())",
    "cat(sprintf('growth %.0f after %.0f closed %.0f tiles %d seconds %.0f\\n',",
    "            (peak - before) / 1e6, (after_snapshot - before) / 1e6,",
    "            (rss('VmRSS') - base) / 1e6, tiles, seconds))",
    "img <- png::readPNG(f)",
    "cat('png', paste(dim(img), collapse = 'x'), '\\n')",
    "cat('red', mean(img[, , 1] > 0.5 & img[, , 2] < 0.2), '\\n')"), timeout = timeout)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, sprintf("png %dx%dx3", n, n))
  red <- as.numeric(sub(".*red ([0-9.e-]+).*", "\\1", res$output))
  expect_gt(red, 0.05)
  m <- as.numeric(regmatches(res$output, regexec(
    "growth (\\d+) after (-?\\d+) closed (-?\\d+) tiles (\\d+)", res$output))[[1]][-1])
  expect_length(m, 4)
  list(growth = m[1], after = m[2], closed = m[3], tiles = m[4], output = res$output)
}

test_that("a 1500 x 1500 snapshot at 3x holds one tile and the picture, and gives it back", {
  m <- snapshot_memory(1500, timeout = 180)
  # 4500^2 large pixels in 5 x 5 tiles.
  expect_identical(m$tiles, 25)
  # Measured 62 to 106 MB (the whole 4500^2 frame took 396 to 856 MB): the
  # 6.75 MB picture and one tile's GL buffers (about 100 bytes a pixel).
  expect_lt(m$growth, 3 * 1500^2 / 1e6 + 200)
  # Given back when the snapshot ends (the window's own buffers stay) ...
  expect_lt(m$after, 40)
  # ... and the device's memory is returned when it closes.
  expect_lt(m$closed, 40)
})

test_that("a 5461 x 5461 snapshot at 3x (the 16383^2 frame that took 13 GB) stays near the PNG's size", {
  mem <- grep("^MemAvailable:", readLines("/proc/meminfo"), value = TRUE)
  skip_if(as.numeric(gsub("[^0-9]", "", mem)) / 1024^2 < 4, "needs about 3 GB of memory")
  m <- snapshot_memory(5461, timeout = 400)
  expect_identical(m$tiles, 289)
  # Measured 175 to 208 MB: the 89 MB picture and one tile. The window's own
  # 5461^2 buffers (1.7 GB) exist before the snapshot and are not counted.
  expect_lt(m$growth, 3 * 5461^2 / 1e6 + 200)
  expect_lt(m$after, 40)
  expect_lt(m$closed, 40)
})
