# Memory of supersampled snapshots, measured in a subprocess (RSS from
# /proc/self/status): the large frame's memory is handed back when the
# snapshot ends and when the device closes.

test_that("a supersampled snapshot's memory is returned after it and after rgl.close()", {
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rss <- function(k) as.numeric(sub('[^0-9]*([0-9]+).*', '\\\\1',",
    "  grep(paste0('^', k, ':'), readLines('/proc/self/status'), value = TRUE))) * 1024",
    "reset_peak <- function() cat('5', file = sprintf('/proc/%d/clear_refs', Sys.getpid()))",
    # GL and VTK libraries loaded and warmed once, so the baseline holds them.
    "rgl.open(64, 64, offscreen = TRUE); rgl.snapshot(tempfile(fileext = '.png')); rgl.close()",
    "invisible(gc()); base <- rss('VmRSS')",
    "rgl.open(1000, 1000, offscreen = TRUE, quality = 'best')",
    "rgl.spheres(0, 0, 0, radius = 1, color = 'red')",
    "f <- tempfile(fileext = '.png')",
    # The window's own frame (and shaders) exist before the measure starts.
    "rglvtk:::rglvtk_render_now(); invisible(gc())",
    "before <- rss('VmRSS'); reset_peak()",
    "rgl.snapshot(f); snapshotWait()",
    "peak <- rss('VmHWM'); after_snapshot <- rss('VmRSS')",
    "rgl.close(); invisible(gc())",
    "cat(sprintf('growth %.0f after %.0f closed %.0f\\n', (peak - before) / 1e6,",
    "            (after_snapshot - before) / 1e6, (rss('VmRSS') - base) / 1e6))",
    "cat('png', paste(dim(png::readPNG(f)), collapse = 'x'), '\\n')"), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "png 1000x1000x3")
  m <- as.numeric(regmatches(res$output, regexec("growth (\\d+) after (-?\\d+) closed (-?\\d+)",
                                                 res$output))[[1]][-1])
  expect_length(m, 3)
  # The 3000 x 3000 frame costs the GL about 32 bytes a pixel while it is
  # rendered (device/Supersampling.h): bounded by that model ...
  expect_lt(m[1], 32 * 3000^2 / 1e6 + 50)
  # ... given back when the snapshot ends (the window's own 1000 x 1000
  # buffers stay) ...
  expect_lt(m[2], 40)
  # ... and the device's memory is returned when it closes.
  expect_lt(m[3], 40)
})
