# rglvtk against raw VTK and rgl, side by side in one run.
#
#   Rscript inst/bench/bench.R [--reps=5] [--out=inst/bench/RESULTS.md] [--cases=points,...]
#                              [--work=DIR: keep the data, driver and pictures there]
#
# Builds the raw-VTK driver (rawvtk.cpp) against the VTK the package uses,
# starts one Xvfb for all three (unless DISPLAY already serves GLX), writes
# the data once, then runs every case for every implementation in its own
# fresh process. Repetitions are interleaved -- rep 1 of every case and
# implementation, then rep 2, ... with the implementations' order rotated --
# so drifts of the machine hit all columns alike. Medians are reported.
#
# Cases, all at 800x800:
#   points       1e6 points, one colour
#   spheres      1e4 spheres, per-sphere radius and colour
#   surface      500 x 500 lit surface
#   translucent  the same surface with alpha 0.5 (exact depth peeling)
#   orbit        360 frames around volcano, one PNG per frame
#   open         device open to the first snapshot
#   memory       peak RSS growth for 1e7 points, bytes per point
# rgl (Debian's r-cran-rgl) is timed where installed and able to open the
# display; otherwise its column is left empty.

options(warn = 1)
bench_dir <- local({
  file_arg <- grep("^--file=", commandArgs(FALSE), value = TRUE)
  if (length(file_arg)) dirname(normalizePath(sub("^--file=", "", file_arg[[1]]))) else "inst/bench"
})
arg_value <- function(name, default) {
  hit <- grep(sprintf("^--%s=", name), commandArgs(TRUE), value = TRUE)
  if (length(hit)) sub(sprintf("^--%s=", name), "", hit[[1]]) else default
}
reps <- as.integer(arg_value("reps", "5"))
out_md <- arg_value("out", file.path(bench_dir, "RESULTS.md"))
all_cases <- c("points", "spheres", "surface", "translucent", "orbit", "open", "memory")
cases <- strsplit(arg_value("cases", paste(all_cases, collapse = ",")), ",")[[1]]
stopifnot(!is.na(reps), reps >= 1, all(cases %in% all_cases))

work <- arg_value("work", file.path(tempdir(), "rglvtk-bench"))
data_dir <- file.path(work, "data")
out_dir <- file.path(work, "out")
dir.create(data_dir, recursive = TRUE, showWarnings = FALSE)
dir.create(out_dir, recursive = TRUE, showWarnings = FALSE)

# ---- the raw-VTK driver -----------------------------------------------------
build_driver <- function() {
  include <- tail(sort(Sys.glob("/usr/include/vtk-9.*")), 1)
  if (!length(include)) stop("no VTK 9 headers under /usr/include")
  suffix <- sub("^vtk", "", basename(include))
  core <- Sys.glob(sprintf("/usr/lib/*/libvtkCommonCore%s.so", suffix))
  if (!length(core)) core <- Sys.glob(sprintf("/usr/lib*/libvtkCommonCore%s.so", suffix))
  if (!length(core)) stop("no libvtkCommonCore", suffix, ".so")
  libdir <- dirname(core[[1]])
  modules <- c("CommonCore", "CommonDataModel", "CommonExecutionModel", "CommonMath",
               "RenderingCore", "RenderingOpenGL2", "RenderingUI", "IOImage")
  exe <- file.path(work, "rawvtk")
  cmd <- c("-O2", "-std=c++17", "-o", exe, file.path(bench_dir, "rawvtk.cpp"),
           paste0("-I", include), paste0("-L", libdir),
           paste0("-lvtk", modules, suffix), paste0("-Wl,-rpath,", libdir))
  cxx <- Sys.getenv("CXX", "g++")
  status <- system2(cxx, cmd)
  if (status != 0) stop("building the raw-VTK driver failed")
  exe
}

# ---- one X server for everyone ----------------------------------------------
start_xvfb <- function() {
  for (n in 90:140) {
    if (!file.exists(sprintf("/tmp/.X11-unix/X%d", n)) && !file.exists(sprintf("/tmp/.X%d-lock", n))) {
      pid <- system(sprintf("Xvfb :%d -screen 0 1280x1024x24 -nolisten tcp +extension GLX >%s 2>&1 & echo $!",
                            n, shQuote(file.path(work, "xvfb.log"))), intern = TRUE)
      for (i in 1:100) {
        if (file.exists(sprintf("/tmp/.X11-unix/X%d", n))) break
        Sys.sleep(0.05)
      }
      Sys.setenv(DISPLAY = sprintf(":%d", n))
      return(as.integer(pid))
    }
  }
  stop("no free X display number")
}

# ---- the data, written once, read by every implementation --------------------
write_doubles <- function(name, x) writeBin(as.double(x), file.path(data_dir, paste0(name, ".bin")))
write_data <- function() {
  set.seed(1)
  n <- 1e6
  write_doubles("points-x", rnorm(n)); write_doubles("points-y", rnorm(n))
  write_doubles("points-z", rnorm(n))
  n <- 1e4
  write_doubles("spheres-x", runif(n)); write_doubles("spheres-y", runif(n))
  write_doubles("spheres-z", runif(n)); write_doubles("spheres-r", runif(n, 0.005, 0.02))
  write_doubles("spheres-rgb", matrix(runif(3 * n), n, 3))
  g <- seq(-3, 3, length.out = 500)
  write_doubles("surface-x", g); write_doubles("surface-y", g)
  write_doubles("surface-z", outer(g, g, function(a, b) sin(a) * cos(b) + 0.1 * a * b))
  write_doubles("volcano-z", datasets::volcano)
  n <- 1e7
  write_doubles("memory-x", rnorm(n)); write_doubles("memory-y", rnorm(n))
  write_doubles("memory-z", rnorm(n))
}

# ---- running one case -------------------------------------------------------
run_case <- function(impl, case) {
  if (impl == "rawvtk") {
    out <- suppressWarnings(system2(driver, c(case, data_dir, out_dir), stdout = TRUE, stderr = TRUE))
  } else {
    rscript <- file.path(R.home("bin"), "Rscript")
    out <- suppressWarnings(system2(rscript, c("--vanilla", file.path(bench_dir, "bench-case.R"),
                                               impl, case, data_dir, out_dir),
                                    stdout = TRUE, stderr = TRUE))
  }
  values <- grep("^[a-z]+=[-0-9.e]+$", out, value = TRUE)
  if (!length(values) || !is.null(attr(out, "status"))) {
    message(sprintf("  %s %s failed:\n    %s", impl, case, paste(tail(out, 5), collapse = "\n    ")))
    return(NULL)
  }
  stats::setNames(as.numeric(sub(".*=", "", values)), sub("=.*", "", values))
}

rgl_available <- function() {
  if (!requireNamespace("rgl", quietly = TRUE)) return(FALSE)
  rscript <- file.path(R.home("bin"), "Rscript")
  out <- suppressWarnings(system2(rscript, c("--vanilla", "-e",
    shQuote("options(rgl.useNULL=FALSE); suppressWarnings(library(rgl)); cat(!rgl.useNULL())")),
    stdout = TRUE, stderr = TRUE))
  identical(tail(out, 1), "TRUE")
}

# ---- main -------------------------------------------------------------------
xvfb_pid <- NULL
if (!nzchar(Sys.getenv("DISPLAY"))) xvfb_pid <- start_xvfb()
on.exit(if (!is.null(xvfb_pid)) tools::pskill(xvfb_pid), add = TRUE)
message("building the raw-VTK driver")
driver <- build_driver()
message("writing the data")
write_data()
impls <- c("rglvtk", "rawvtk", if (rgl_available()) "rgl")
message("implementations: ", paste(impls, collapse = ", "), "; display ", Sys.getenv("DISPLAY"))

results <- list()  # results[[case]][[impl]] = list of named numeric vectors
for (rep in seq_len(reps)) {
  for (case in cases) {
    order <- impls[(seq_along(impls) + rep - 2) %% length(impls) + 1]
    for (impl in order) {
      message(sprintf("rep %d/%d  %-11s %s", rep, reps, case, impl))
      v <- run_case(impl, case)
      if (!is.null(v)) results[[case]][[impl]] <- c(results[[case]][[impl]], list(v))
    }
  }
}
if (!is.null(xvfb_pid)) { tools::pskill(xvfb_pid); xvfb_pid <- NULL }

medians <- function(case, impl) {
  runs <- results[[case]][[impl]]
  if (!length(runs)) return(NULL)
  m <- do.call(rbind, runs)
  apply(m, 2, stats::median)
}

phase_labels <- c(build = "build", render = "first render", turn = "re-render after 1° turn",
                  snapshot = "PNG snapshot", frames = "360 frames with PNG",
                  open = "open to first snapshot", bytes = "peak RSS growth")
rows <- list()
for (case in cases) {
  per_impl <- lapply(stats::setNames(impls, impls), function(i) medians(case, i))
  phases <- unique(unlist(lapply(per_impl, names)))
  if (case %in% c("points", "spheres", "surface", "translucent")) phases <- c(phases, "total")
  for (phase in phases) {
    value <- function(i) {
      m <- per_impl[[i]]
      if (is.null(m)) return(NA_real_)
      if (phase == "total") sum(m[c("build", "render", "turn", "snapshot")]) else m[[phase]]
    }
    rows[[length(rows) + 1]] <- data.frame(
      case = case, phase = if (phase == "total") "total" else phase_labels[[phase]],
      rglvtk = value("rglvtk"), rawvtk = value("rawvtk"),
      rgl = if ("rgl" %in% impls) value("rgl") else NA_real_, stringsAsFactors = FALSE)
  }
}
table <- do.call(rbind, rows)
table$vs_raw <- table$rglvtk / table$rawvtk
table$rgl_over <- table$rgl / table$rglvtk

# The issue's targets: on totals (and the loop, open, memory).
targets <- data.frame(
  case = c("points", "spheres", "surface", "translucent", "orbit"),
  rgl_factor = c(2, 20, 1.3, 2, 1.5), stringsAsFactors = FALSE)

format_value <- function(x, phase) {
  ifelse(is.na(x), "–",
         if (phase == "peak RSS growth") sprintf("%.1f B/pt", x / 1e7) else sprintf("%.1f ms", 1000 * x))
}
format_ratio <- function(x) ifelse(is.na(x) | !is.finite(x), "–", sprintf("%.2f×", x))

machine <- local({
  cpu <- grep("^model name", readLines("/proc/cpuinfo"), value = TRUE)
  cpu <- if (length(cpu)) sub(".*: *", "", cpu[[1]]) else "unknown CPU"
  mem <- grep("^MemTotal", readLines("/proc/meminfo"), value = TRUE)
  sprintf("%s, %d cores, %s; %s; R %s; VTK %s; rgl %s",
          cpu, parallel::detectCores(), sub("MemTotal: *", "", mem),
          utils::sessionInfo()$running, paste(R.version$major, R.version$minor, sep = "."),
          sub("^vtk-", "", basename(tail(sort(Sys.glob("/usr/include/vtk-9.*")), 1))),
          if ("rgl" %in% impls) as.character(utils::packageVersion("rgl")) else "not installed")
})

lines <- c(
  "# rglvtk against raw VTK and rgl",
  "",
  sprintf("Measured %s on %s.", format(Sys.time(), "%Y-%m-%d %H:%M %Z"), machine),
  sprintf("`Rscript inst/bench/bench.R --reps=%d`: every case in a fresh process per implementation,", reps),
  sprintf("%d interleaved repetitions, medians; 800×800, Mesa llvmpipe under one Xvfb.", reps),
  "rglvtk and raw VTK render offscreen; rgl (no offscreen device) draws into a window on the same server.",
  "vs raw = rglvtk / raw VTK (target ≤ 1.10); rgl/rglvtk = how many times faster rglvtk is than rgl.",
  "",
  "| case | phase | rglvtk | raw VTK | rgl | vs raw | rgl/rglvtk |",
  "|---|---|---:|---:|---:|---:|---:|")
for (i in seq_len(nrow(table))) {
  r <- table[i, ]
  lines <- c(lines, sprintf("| %s | %s | %s | %s | %s | %s | %s |", r$case, r$phase,
                            format_value(r$rglvtk, r$phase), format_value(r$rawvtk, r$phase),
                            format_value(r$rgl, r$phase), format_ratio(r$vs_raw),
                            format_ratio(r$rgl_over)))
}
lines <- c(lines, "", "## Targets", "",
           "| case | measure | target | measured | met |", "|---|---|---:|---:|---|")
check <- function(case, phase, what, target, measured, ok) {
  sprintf("| %s | %s | %s | %s | %s |", case, what, target, measured,
          if (is.na(ok)) "–" else if (ok) "yes" else "**no**")
}
for (case in intersect(cases, c(targets$case, "open"))) {
  key <- switch(case, orbit = "360 frames with PNG", open = "open to first snapshot", "total")
  r <- table[table$case == case & table$phase == key, ]
  lines <- c(lines, check(case, key, "rglvtk / raw VTK", "≤ 1.10", format_ratio(r$vs_raw),
                          r$vs_raw <= 1.10))
  f <- targets$rgl_factor[targets$case == case]
  if (length(f)) {
    lines <- c(lines, check(case, key, "rgl / rglvtk", sprintf("≥ %.1f", f),
                            format_ratio(r$rgl_over), r$rgl_over >= f))
  }
}
if ("memory" %in% cases) {
  r <- table[table$case == "memory", ]
  lines <- c(lines, check("memory", "", "peak RSS growth per point, 1e7 points",
                          "one copy (24 B/pt)", format_value(r$rglvtk, r$phase),
                          r$rglvtk / 1e7 <= 24))
}
# Each implementation must have drawn the scene: the share of each final
# picture that is not the white background (a timing of an empty frame
# would be worthless).
drawn <- function(impl, case) {
  file <- file.path(out_dir, sprintf("%s-%s.png", impl, case))
  if (!file.exists(file)) return(NA_real_)
  img <- png::readPNG(file)
  mean(img[, , 1] < 0.95 | img[, , 2] < 0.95 | img[, , 3] < 0.95)
}
picture_cases <- intersect(cases, c("points", "spheres", "surface", "translucent", "memory"))
if (length(picture_cases) && requireNamespace("png", quietly = TRUE)) {
  lines <- c(lines, "", "## Pictures", "",
             "Share of each implementation's last picture that is not background (all must draw):",
             "", paste0("| case | ", paste(impls, collapse = " | "), " |"),
             paste0("|---|", paste(rep("---:", length(impls)), collapse = "|"), "|"))
  for (case in picture_cases) {
    shares <- vapply(impls, drawn, numeric(1), case = case)
    lines <- c(lines, sprintf("| %s | %s |", case,
                              paste(ifelse(is.na(shares), "–", sprintf("%.1f %%", 100 * shares)),
                                    collapse = " | ")))
    empty <- impls[!is.na(shares) & shares < 0.001]
    if (length(empty)) warning(sprintf("%s: %s drew nothing", case, paste(empty, collapse = ", ")))
  }
}
cat(lines, sep = "\n")
cat("\n")
# RESULTS.md keeps its hand-written profile below the generated part.
begin <- "<!-- bench.R: generated from here -->"
end <- "<!-- bench.R: generated up to here -->"
rest <- character()
if (file.exists(out_md)) {
  old <- readLines(out_md)
  stop_at <- match(end, old)
  if (!is.na(stop_at)) rest <- old[-seq_len(stop_at)]
}
writeLines(c(begin, lines, end, rest), out_md)
message("pictures in ", out_dir, "; results in ", out_md)
