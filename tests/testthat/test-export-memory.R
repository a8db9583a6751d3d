# Exports refused before they start when their estimated memory does not
# fit (src/export/ExportScene.h requireExportMemory): in a subprocess
# under `ulimit -v` (run_r_limited(), helper-render.R; base/Memory's
# availableMemory() reads the limit), so that an export that was not refused
# fails on an allocation instead of meeting the OOM killer.

# Each export's message, or "ok", and the seconds it took; the file must not
# exist after a refusal.
export_lines <- c(
  "try_export <- function(label, f, path) {",
  "  t <- system.time(msg <- tryCatch({ f(path); 'ok' }, error = conditionMessage))[['elapsed']]",
  "  cat(sprintf('%s [%s] %.1f s exists %s\\n', label, msg, t, file.exists(path)))",
  "}")

# try_export()'s line for `label`, checked as a refusal: no file, at once,
# and `message` (a regular expression).
expect_refused <- function(output, label, message) {
  line <- regmatches(output, regexpr(sprintf("(?m)^%s \\[.*$", label), output, perl = TRUE))
  expect_length(line, 1)
  expect_match(line, message, info = output)
  expect_match(line, "exists FALSE")
  expect_lt(as.numeric(sub(".*\\] ([0-9.]+) s.*", "\\1", line)), 3)
}

test_that("mesh exports whose solids cannot fit are refused before any work", {
  res <- run_r_limited(c(export_lines,
    "open3d(windowRect = c(0, 0, 100, 100), offscreen = TRUE)",
    "set.seed(1); segments3d(runif(2e5), runif(2e5), runif(2e5))",
    # 1e5 segments as cylinders of 200 sides: 2.4e8 flat vertices.
    "try_export('obj', function(p) writeOBJ(p, lineSides = 200), tempfile(fileext = '.obj'))",
    "try_export('stl', function(p) writeSTL(p, lineSides = 200), tempfile(fileext = '.stl'))",
    "try_export('ply', function(p) writePLY(p, lineSides = 200), tempfile(fileext = '.ply'))",
    # The same segments as lines fit.
    "try_export('obj-lines', function(p) writeOBJ(p, linesAsLines = TRUE), tempfile(fileext = '.obj'))"),
    limit_kb = 6e6)
  expect_identical(res$status, 0L, info = res$output)
  for (f in c("obj", "stl", "ply")) {
    expect_refused(res$output, f, sprintf(paste(
      "the %s file of 2.4e8 vertices need about [0-9]+ GB of memory,",
      "but only [0-9.]+ (GB|MB) are available"), toupper(f)))
  }
  expect_match(res$output, "obj-lines [ok]", fixed = TRUE)
})

test_that("glTF, VTK and widget exports of meshes that cannot fit are refused first", {
  res <- run_r_limited(c(export_lines,
    "open3d(windowRect = c(0, 0, 100, 100), offscreen = TRUE)",
    # 1e6 spheres of 561 mesh vertices each (the device draws imposters).
    "set.seed(1); spheres3d(runif(1e6), runif(1e6), runif(1e6), radius = 0.001)",
    "try_export('glb', writeGLTF, tempfile(fileext = '.glb'))",
    "try_export('gltf', writeGLTF, tempfile(fileext = '.gltf'))",
    "try_export('vtp', writeVTK, tempfile(fileext = '.vtp'))",
    "try_export('widget', function(p) rglwidget(), tempfile())"),
    limit_kb = 6e6)
  expect_identical(res$status, 0L, info = res$output)
  # (The sphere meshes' own check refused these before, once building began.)
  for (f in c("glb", "gltf", "vtp", "widget")) {
    what <- switch(f, glb = "the .glb file", gltf = "the .gltf file", vtp = "the VTK file",
                   widget = "the web viewer's scene")
    expect_refused(res$output, f, paste0(what, " of 5.6e8 vertices need about [0-9]+ GB of memory"))
  }
})
