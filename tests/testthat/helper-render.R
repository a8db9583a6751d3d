# Rendering helpers: render offscreen, read the PNG back, assert on pixels.

# Reproducible pictures: always the private Xvfb, whatever DISPLAY says.
options(rglvtk.display = "private")

close_all <- function() {
  while (rgl.cur() != 0) rgl.close()
}

# Opens a fresh offscreen device that is closed when the calling test ends.
# The tests' pictures are laid out for the viewpoint of rgl.viewpoint()'s
# defaults (fov 60), not for the 90 degrees of a new device (RGL's first view).
local_device <- function(width = 64, height = 64, env = parent.frame()) {
  id <- rgl.open(width = width, height = height, offscreen = TRUE)
  rgl.viewpoint()
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) {
    rgl.set(id)
    rgl.close()
  }, envir = env)
  id
}

# Snapshot of the current device as an array [row, column, channel] in 0..255.
# On failure of the calling test the PNG is kept and its path reported.
snapshot_pixels <- function(name = "snapshot", env = parent.frame()) {
  dir <- file.path(tempdir(), "rglvtk-test-pngs")
  dir.create(dir, showWarnings = FALSE)
  file <- tempfile(paste0(name, "-"), tmpdir = dir, fileext = ".png")
  # Read at once, as user code does: the file is complete when
  # rgl.snapshot() returns.
  rgl.snapshot(file)
  img <- png::readPNG(file) * 255
  attr(img, "file") <- file
  img
}

# Share of pixels whose colour is within `tol` (0..255 per channel) of `rgb`.
share_of_colour <- function(img, rgb, tol = 2) {
  d <- abs(img[, , 1] - rgb[1]) <= tol & abs(img[, , 2] - rgb[2]) <= tol &
    abs(img[, , 3] - rgb[3]) <= tol
  mean(d)
}

expect_all_pixels <- function(img, rgb, tol = 2) {
  share <- share_of_colour(img, rgb, tol)
  expect(share == 1, sprintf("only %.1f%% of the pixels are (%s); picture kept at %s",
                             100 * share, paste(rgb, collapse = ", "), attr(img, "file")))
  invisible(img)
}

# Runs R code in a fresh Rscript process; returns exit status and output.
# `env` is a character vector of NAME=value settings ("DISPLAY=" unsets it).
run_r <- function(code, env = character(), timeout = 120) {
  script <- tempfile(fileext = ".R")
  writeLines(c("library(rglvtk)", code), script)
  out <- tempfile(fileext = ".txt")
  status <- suppressWarnings(system2(file.path(R.home("bin"), "Rscript"),
                                     c("--vanilla", shQuote(script)),
                                     stdout = out, stderr = out, env = env,
                                     timeout = timeout))
  list(status = status, output = paste(readLines(out, warn = FALSE), collapse = "\n"))
}

# Runs `code` (lines of an R script, which loads rglvtk itself) in its own
# Rscript under a file-size limit of `kib` KiB, past which writes fail
# (EFBIG) as on a full disk (SIGXFSZ ignored). Returns the output as one
# string.
run_r_with_file_limit <- function(code, kib = 64) {
  script <- tempfile(fileext = ".R")
  writeLines(code, script)
  out <- system(sprintf("sh -c \"trap '' XFSZ; ulimit -f %d; '%s' --vanilla '%s'\" 2>&1", kib,
                        file.path(R.home("bin"), "Rscript"), script), intern = TRUE)
  paste(out, collapse = "\n")
}

# Runs R code in a fresh process under `ulimit -v` (KB; NULL for none).
run_r_limited <- function(code, limit_kb = NULL, timeout = 120) {
  # Under tools/sanitize.sh R runs with AddressSanitizer preloaded, whose
  # shadow memory needs terabytes of address space: no ulimit -v leaves room.
  skip_if(!is.null(limit_kb) && grepl("asan", Sys.getenv("LD_PRELOAD")),
          "AddressSanitizer cannot run under ulimit -v")
  script <- tempfile(fileext = ".R")
  writeLines(c("library(rglvtk)", "options(rglvtk.display = 'private')", code), script)
  out <- tempfile(fileext = ".txt")
  cmd <- sprintf("%s%s --vanilla %s", if (is.null(limit_kb)) "" else
                   sprintf("ulimit -v %d; exec ", as.integer(limit_kb)),
                 shQuote(file.path(R.home("bin"), "Rscript")), shQuote(script))
  status <- suppressWarnings(system2("bash", c("-c", shQuote(cmd)), stdout = out, stderr = out,
                                     timeout = timeout))
  list(status = status, output = paste(readLines(out, warn = FALSE), collapse = "\n"))
}

process_exists <- function(pid) {
  file.exists(sprintf("/proc/%d", pid)) &&
    !any(grepl("^State:\\s+Z", readLines(sprintf("/proc/%d/status", pid), warn = FALSE)))
}

wait_until <- function(condition, seconds = 5) {
  deadline <- Sys.time() + seconds
  while (!condition() && Sys.time() < deadline) Sys.sleep(0.05)
  condition()
}

# A stand-in for the user's own X server: an Xvfb started by the test.
# Returns list(display, pid); stopped when the calling test ends.
local_user_display <- function(args = "", env = parent.frame()) {
  xvfb <- Sys.which("Xvfb")
  if (!nzchar(xvfb)) testthat::fail("Xvfb is not installed")
  for (n in sample(200:900, 20)) {
    if (file.exists(sprintf("/tmp/.X11-unix/X%d", n)) ||
        file.exists(sprintf("/tmp/.X%d-lock", n))) next
    pid <- as.integer(system(sprintf(
      "%s :%d -nolisten tcp -screen 0 640x480x24 %s >/dev/null 2>&1 & echo $!",
      xvfb, n, args), intern = TRUE))
    if (wait_until(function() file.exists(sprintf("/tmp/.X11-unix/X%d", n)), 10)) {
      withr::defer(tools::pskill(pid), envir = env)
      return(list(display = sprintf(":%d", n), pid = pid))
    }
    tools::pskill(pid)
  }
  testthat::fail("could not start a test X server")
}

# An X server that accepts connections but never answers: a stopped Xvfb
# (the kernel still accepts connections on its socket). Continued and stopped
# when the calling test ends.
local_stopped_display <- function(env = parent.frame()) {
  user <- local_user_display(env = env)
  tools::pskill(user$pid, tools::SIGSTOP)
  withr::defer(tools::pskill(user$pid, tools::SIGCONT), envir = env)  # runs before the stop
  user
}

# Pixels of `img` within `tol` of `rgb`, as a logical matrix [row, column].
colour_mask <- function(img, rgb, tol = 2) {
  abs(img[, , 1] - rgb[1]) <= tol & abs(img[, , 2] - rgb[2]) <= tol &
    abs(img[, , 3] - rgb[3]) <= tol
}

# Number of pixels that are not the background colour.
count_not <- function(img, rgb = c(0, 0, 0), tol = 2) sum(!colour_mask(img, rgb, tol))

# Centre (column, row) of the pixels of one colour; NA when there are none.
centre_of <- function(img, rgb, tol = 2) {
  m <- colour_mask(img, rgb, tol)
  if (!any(m)) return(c(x = NA_real_, y = NA_real_))
  idx <- which(m, arr.ind = TRUE)
  c(x = mean(idx[, "col"]), y = mean(idx[, "row"]))
}

# A triangle in the z = 0 plane, counter-clockwise seen from +z (the front).
tri_x <- c(-1, 1, 0)
tri_y <- c(-1, -1, 1)
tri_z <- c(0, 0, 0)

# A unit sphere of quads (counter-clockwise seen from outside), for lighting.
sphere_quads <- function(n = 24, centre = c(0, 0, 0), radius = 1) {
  th <- seq(0, 2 * pi, length.out = 2 * n + 1)
  ph <- seq(-pi / 2, pi / 2, length.out = n + 1)
  i <- rep(seq_len(2 * n), n)
  j <- rep(seq_len(n), each = 2 * n)
  ti <- cbind(th[i], th[i + 1], th[i + 1], th[i])
  pj <- cbind(ph[j], ph[j], ph[j + 1], ph[j + 1])
  flat <- function(m) as.vector(t(m))
  list(x = centre[1] + radius * flat(cos(pj) * sin(ti)),
       y = centre[2] + radius * flat(sin(pj)),
       z = centre[3] + radius * flat(cos(pj) * cos(ti)))
}

# Mean brightness (red channel) of the left and right halves of the lit pixels.
half_brightness <- function(img) {
  w <- dim(img)[2]
  r <- img[, , 1]
  c(left = mean(r[, seq_len(w %/% 2)]), right = mean(r[, (w %/% 2 + 1):w]))
}

# R code (for run_r()) that defines drag(button, from, to): an xdotool drag
# in the current device's window, pixel positions from its top left.
xdotool_drag_code <- function() {
  c("win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "drag <- function(button, from, to) {",
    "  system(sprintf(paste('xdotool mousemove --window %1$s %2$d %3$d mousedown %6$d',",
    "                       'mousemove --window %1$s %4$d %5$d mouseup %6$d &'),",
    "                 win, from[1], from[2], to[1], to[2], button))",
    "}")
}

# A PDF rasterised by pdftoppm at one point per pixel, without
# anti-aliasing, as an array [row, column, channel] in 0..255.
rasterise_pdf <- function(pdf) {
  stem <- tempfile()
  system2("pdftoppm", c("-png", "-r", "72", "-aa", "no", "-aaVector", "no", "-singlefile",
                        shQuote(pdf), shQuote(stem)))
  png::readPNG(paste0(stem, ".png")) * 255
}

# What a fuzzing subprocess (test-fuzz.R, test-fuzz3d.R) must have printed: it lived,
# reached the error paths (over 100 failed calls), every failed call left the scene as
# it was, and no call was slow.
expect_fuzz_survived <- function(res) {
  tail_of <- function(s) substr(s, max(1, nchar(s) - 3000), nchar(s))
  expect_identical(res$status, 0L, info = tail_of(res$output))
  expect_match(res$output, "alive")
  m <- regmatches(res$output, regexec("failures (\\d+) unchanged (\\d+)", res$output))[[1]]
  expect_length(m, 3)
  expect_gt(as.integer(m[2]), 100)
  expect_identical(m[2], m[3], info = tail_of(res$output))
  expect_false(grepl("CHANGED:", res$output), info = tail_of(res$output))
  expect_false(grepl("SLOW:", res$output), info = tail_of(res$output))
}
