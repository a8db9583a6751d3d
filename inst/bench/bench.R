# rglvtk against raw VTK and rgl, side by side in one run.
#
#   Rscript inst/bench/bench.R [--reps=5] [--out=inst/bench/RESULTS.md] [--cases=points,...]
#       [--scaling=points,surface,spheres | none] [--scale-reps=3]
#       [--scale-points=1e4,1e5,1e6,1e7] [--scale-surface=100,500,1000,2000]
#       [--scale-spheres=1e3,1e4,1e5,1e6] [--rgl-cap=20]
#       [--readme=README.md | none] [--work=DIR: keep the data, driver and pictures there]
#
# Builds the raw-VTK driver (rawvtk.cpp) against the VTK the package uses,
# starts one Xvfb for all three (unless DISPLAY already serves GLX), writes
# the data once, then runs every case for every implementation in its own
# fresh process. Repetitions are interleaved -- rep 1 of every case and
# implementation, then rep 2, ... with the implementations' order rotated --
# so drifts of the machine hit all columns alike. Each median is reported
# with the least and the largest of its repetitions.
#
# Cases, all at 800x800:
#   points       1e6 points, one colour
#   spheres      1e4 spheres, per-sphere radius and colour
#   surface      500 x 500 lit surface
#   translucent  the same surface with alpha 0.5 (exact depth peeling)
#   orbit        360 frames around volcano, one PNG per frame
#   open         device open to the first snapshot
#   memory       peak RSS growth for 1e7 points, bytes per point
# The scaling table times build, first render and PNG of points, surfaces
# and spheres over their sizes (rglvtk and rgl; raw VTK is left out), with
# the time per element. rgl is not run at sizes above the first one that
# took it longer than --rgl-cap seconds (a 1e6-sphere scene would take rgl
# many minutes); its cells say so.
#
# A run of every case with at least 5 repetitions rewrites the table between
# the markers "<!-- bench.R: README table -->" and "<!-- bench.R: end of
# README table -->" in README.md (--readme names another file, or none);
# smaller runs leave README alone. rgl (Debian's r-cran-rgl) is timed where
# installed and able to open the display; otherwise its column is left empty.

options(warn = 1)
started <- Sys.time()
load_at_start <- readLines("/proc/loadavg")
bench_dir <- local({
  file_arg <- grep("^--file=", commandArgs(FALSE), value = TRUE)
  if (length(file_arg)) dirname(normalizePath(sub("^--file=", "", file_arg[[1]]))) else "inst/bench"
})
arg_value <- function(name, default) {
  hit <- grep(sprintf("^--%s=", name), commandArgs(TRUE), value = TRUE)
  if (length(hit)) sub(sprintf("^--%s=", name), "", hit[[1]]) else default
}
arg_list <- function(name, default) {
  v <- arg_value(name, default)
  if (identical(v, "none") || !nzchar(v)) character() else strsplit(v, ",")[[1]]
}
reps <- as.integer(arg_value("reps", "5"))
scale_reps <- as.integer(arg_value("scale-reps", "3"))
rgl_cap <- as.numeric(arg_value("rgl-cap", "20"))
out_md <- arg_value("out", file.path(bench_dir, "RESULTS.md"))
all_cases <- c("points", "spheres", "surface", "translucent", "orbit", "open", "memory")
cases <- arg_list("cases", paste(all_cases, collapse = ","))
scaling <- arg_list("scaling", "points,surface,spheres")
scale_sizes <- list(
  points = as.numeric(arg_list("scale-points", "1e4,1e5,1e6,1e7")),
  surface = as.numeric(arg_list("scale-surface", "100,500,1000,2000")),
  spheres = as.numeric(arg_list("scale-spheres", "1e3,1e4,1e5,1e6")))
readme <- arg_value("readme", if (length(cases) == length(all_cases) && reps >= 5) {
  file.path(bench_dir, "..", "..", "README.md")
} else "none")
stopifnot(!is.na(reps), reps >= 1, !is.na(scale_reps), scale_reps >= 1, all(cases %in% all_cases),
          all(scaling %in% names(scale_sizes)), !is.na(rgl_cap),
          !anyNA(unlist(scale_sizes)))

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
source(file.path(bench_dir, "bench-data.R"))  # write_data(data_dir)

# ---- running one case -------------------------------------------------------
run_case <- function(impl, case, timeout = 600) {
  if (impl == "rawvtk") {
    out <- suppressWarnings(system2(driver, c(case, data_dir, out_dir), stdout = TRUE, stderr = TRUE,
                                    timeout = timeout))
  } else {
    rscript <- file.path(R.home("bin"), "Rscript")
    out <- suppressWarnings(system2(rscript, c("--vanilla", file.path(bench_dir, "bench-case.R"),
                                               impl, case, data_dir, out_dir),
                                    stdout = TRUE, stderr = TRUE, timeout = timeout))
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
write_data(data_dir)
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

# ---- the scaling table: rglvtk and rgl over sizes ---------------------------
scale_impls <- intersect(c("rglvtk", "rgl"), impls)
scale_results <- list()  # scale_results[[kind]][[size]][[impl]] = numeric vector of totals
rgl_stopped <- list()    # kind -> the size above which rgl is not run
scale_key <- function(n) format(n, scientific = FALSE, trim = TRUE)
for (rep in seq_len(scale_reps)) {
  for (kind in scaling) {
    for (n in scale_sizes[[kind]]) {
      order <- scale_impls[(seq_along(scale_impls) + rep - 2) %% length(scale_impls) + 1]
      for (impl in order) {
        if (impl == "rgl" && !is.null(rgl_stopped[[kind]]) && n > rgl_stopped[[kind]]) next
        case <- sprintf("scale-%s-%s", kind, scale_key(n))
        message(sprintf("scaling rep %d/%d  %-8s %-9s %s", rep, scale_reps, kind, scale_key(n), impl))
        v <- run_case(impl, case, timeout = if (impl == "rgl") max(60, 4 * rgl_cap) else 600)
        total <- if (is.null(v)) NA_real_ else sum(v[c("build", "render", "snapshot")])
        if (impl == "rgl" && (is.na(total) || total > rgl_cap)) {
          rgl_stopped[[kind]] <- min(c(n, rgl_stopped[[kind]]))
        }
        if (!is.na(total)) {
          scale_results[[kind]][[scale_key(n)]][[impl]] <- c(scale_results[[kind]][[scale_key(n)]][[impl]], total)
        }
      }
    }
  }
}
if (!is.null(xvfb_pid)) { tools::pskill(xvfb_pid); xvfb_pid <- NULL }

# ---- tables --------------------------------------------------------------------
# min / median / max of each phase over the repetitions (and of the total
# of each repetition, not the sum of the medians).
spread <- function(case, impl, phase) {
  runs <- results[[case]][[impl]]
  if (!length(runs)) return(c(NA_real_, NA_real_, NA_real_))
  m <- do.call(rbind, runs)
  x <- if (phase == "total") rowSums(m[, c("build", "render", "turn", "snapshot"), drop = FALSE]) else m[, phase]
  c(min(x), stats::median(x), max(x))
}

phase_labels <- c(build = "build", render = "first render", turn = "re-render after 1° turn",
                  snapshot = "PNG snapshot", frames = "360 frames with PNG",
                  open = "open to first snapshot", bytes = "peak RSS growth")
rows <- list()
for (case in cases) {
  phases <- unique(unlist(lapply(impls, function(i) names(results[[case]][[i]][[1]]))))
  if (case %in% c("points", "spheres", "surface", "translucent")) phases <- c(phases, "total")
  for (phase in phases) {
    s <- lapply(stats::setNames(impls, impls), function(i) spread(case, i, phase))
    get <- function(i, k) if (i %in% impls) s[[i]][[k]] else NA_real_
    rows[[length(rows) + 1]] <- data.frame(
      case = case, key = phase, phase = if (phase == "total") "total" else phase_labels[[phase]],
      rglvtk = get("rglvtk", 2), rglvtk_min = get("rglvtk", 1), rglvtk_max = get("rglvtk", 3),
      rawvtk = get("rawvtk", 2), rawvtk_min = get("rawvtk", 1), rawvtk_max = get("rawvtk", 3),
      rgl = get("rgl", 2), rgl_min = get("rgl", 1), rgl_max = get("rgl", 3),
      stringsAsFactors = FALSE)
  }
}
table <- do.call(rbind, rows)
table$vs_raw <- table$rglvtk / table$rawvtk
table$rgl_over <- table$rgl / table$rglvtk

# Issue 21's targets: rgl / rglvtk on totals (and the loop).
targets <- data.frame(
  case = c("points", "spheres", "surface", "translucent", "orbit"),
  rgl_factor = c(2.5, 30, 2, 3, 2), stringsAsFactors = FALSE)

format_one <- function(x, phase) {
  if (is.na(x)) return("–")
  if (phase == "peak RSS growth") return(sprintf("%.1f B/pt", x / 1e7))
  if (x >= 10) sprintf("%.1f s", x) else sprintf("%.1f ms", 1000 * x)
}
format_range <- function(lo, hi, phase) {
  if (is.na(lo)) return("")
  if (phase == "peak RSS growth") return(sprintf(" (%.1f–%.1f)", lo / 1e7, hi / 1e7))
  if (hi >= 10) sprintf(" (%.1f–%.1f)", lo, hi) else sprintf(" (%.0f–%.0f)", 1000 * lo, 1000 * hi)
}
format_value <- function(x, lo, hi, phase) {
  vapply(seq_along(x), function(k) paste0(format_one(x[k], phase), format_range(lo[k], hi[k], phase)),
         character(1))
}
format_ratio <- function(x) ifelse(is.na(x) | !is.finite(x), "–", sprintf("%.2f×", x))

machine <- local({
  cpu <- grep("^model name", readLines("/proc/cpuinfo"), value = TRUE)
  cpu <- if (length(cpu)) sub(".*: *", "", cpu[[1]]) else "unknown CPU"
  mem <- grep("^MemTotal", readLines("/proc/meminfo"), value = TRUE)
  mem <- as.numeric(sub("[^0-9]*([0-9]+).*", "\\1", mem)) * 1024
  gl <- "Mesa llvmpipe"
  sprintf("%s, %d cores, %.1f GB RAM; %s; R %s; VTK %s; rgl %s; %s",
          cpu, parallel::detectCores(), mem / 1e9,
          utils::sessionInfo()$running, paste(R.version$major, R.version$minor, sep = "."),
          sub("^vtk-", "", basename(tail(sort(Sys.glob("/usr/include/vtk-9.*")), 1))),
          if ("rgl" %in% impls) as.character(utils::packageVersion("rgl")) else "not installed", gl)
})
load_start <- load_at_start
load_end <- readLines("/proc/loadavg")
duration <- as.numeric(Sys.time() - started, units = "mins")
command <- paste(c("Rscript inst/bench/bench.R", commandArgs(TRUE)), collapse = " ")

lines <- c(
  "# rglvtk against raw VTK and rgl",
  "",
  sprintf("Measured %s on %s.", format(started, "%Y-%m-%d %H:%M %Z"), machine),
  sprintf("Load average (1, 5, 15 min) at the start: %s; at the end: %s.",
          paste(strsplit(load_start, " ")[[1]][1:3], collapse = ", "),
          paste(strsplit(load_end, " ")[[1]][1:3], collapse = ", ")),
  sprintf("`%s` took %.1f minutes: every case in a fresh process per implementation,", command, duration),
  sprintf("%d interleaved repetitions; each cell is the median with (least–largest) of the repetitions;", reps),
  "800×800, Mesa llvmpipe under one Xvfb.",
  "rglvtk and raw VTK render offscreen; rgl (no offscreen device) draws into a window on the same server.",
  "rglvtk's snapshot times end when rgl.snapshot() returns, with its PNG complete on disk (no background writing).",
  "vs raw = rglvtk / raw VTK (target ≤ 1.10); rgl/rglvtk = how many times faster rglvtk is than rgl (medians).",
  "",
  "| case | phase | rglvtk | raw VTK | rgl | vs raw | rgl/rglvtk |",
  "|---|---|---:|---:|---:|---:|---:|")
for (i in seq_len(nrow(table))) {
  r <- table[i, ]
  lines <- c(lines, sprintf("| %s | %s | %s | %s | %s | %s | %s |", r$case, r$phase,
                            format_value(r$rglvtk, r$rglvtk_min, r$rglvtk_max, r$phase),
                            format_value(r$rawvtk, r$rawvtk_min, r$rawvtk_max, r$phase),
                            format_value(r$rgl, r$rgl_min, r$rgl_max, r$phase),
                            format_ratio(r$vs_raw), format_ratio(r$rgl_over)))
}
lines <- c(lines, "", "## Targets", "",
           "| case | measure | target | measured | met |", "|---|---|---:|---:|---|")
check <- function(case, what, target, measured, ok) {
  sprintf("| %s | %s | %s | %s | %s |", case, what, target, measured,
          if (is.na(ok)) "–" else if (ok) "yes" else "**no**")
}
for (case in intersect(cases, c(targets$case, "open"))) {
  key <- switch(case, orbit = "frames", open = "open", "total")
  r <- table[table$case == case & table$key == key, ]
  lines <- c(lines, check(case, "rglvtk / raw VTK", "≤ 1.10", format_ratio(r$vs_raw), r$vs_raw <= 1.10))
  f <- targets$rgl_factor[targets$case == case]
  if (length(f)) {
    lines <- c(lines, check(case, "rgl / rglvtk", sprintf("≥ %.1f", f), format_ratio(r$rgl_over),
                            r$rgl_over >= f))
  }
}
if ("memory" %in% cases) {
  r <- table[table$case == "memory", ]
  lines <- c(lines, check("memory", "peak RSS growth per point, 1e7 points", "≤ 40 B/pt",
                          format_one(r$rglvtk, r$phase), r$rglvtk / 1e7 <= 40))
}

# ---- the scaling table -----------------------------------------------------------
scale_label <- function(kind, n) {
  count <- sub("e\\+0*", "e", format(n, scientific = TRUE))  # 1e+04 -> 1e4
  switch(kind, points = sprintf("%s points", count), surface = sprintf("%s² surface", scale_key(n)),
         spheres = sprintf("%s spheres", count))
}
elements <- function(kind, n) if (kind == "surface") n^2 else n
per_element <- function(t, m) {
  if (is.na(t)) return("–")
  ns <- 1e9 * t / m
  if (ns >= 1000) sprintf("%.2f µs", ns / 1000) else sprintf("%.0f ns", ns)
}
scale_cell <- function(x) {
  if (!length(x)) return(c("–", NA_real_))
  c(format_value(stats::median(x), min(x), max(x), ""), stats::median(x))
}
if (length(scaling)) {
  lines <- c(lines, "", "## Scaling", "",
             sprintf(paste("Build, first render and PNG (complete on disk) of one scene, 800×800; median",
                           "(least–largest) of %d repetitions, and the median per element (point, sphere,",
                           "surface vertex). rgl is not run above the first size that took it longer than",
                           "%g s."), scale_reps, rgl_cap),
             "",
             "| scene | rglvtk | per element | rgl | per element | rgl/rglvtk |",
             "|---|---:|---:|---:|---:|---:|")
  for (kind in scaling) {
    for (n in scale_sizes[[kind]]) {
      cell <- scale_results[[kind]][[scale_key(n)]]
      v <- scale_cell(cell[["rglvtk"]])
      g <- if ("rgl" %in% scale_impls) scale_cell(cell[["rgl"]]) else c("–", NA_real_)
      if ("rgl" %in% scale_impls && !length(cell[["rgl"]]) && !is.null(rgl_stopped[[kind]]) &&
          n > rgl_stopped[[kind]]) g[1] <- sprintf("not run (> %g s)", rgl_cap)
      m <- elements(kind, n)
      lines <- c(lines, sprintf("| %s | %s | %s | %s | %s | %s |", scale_label(kind, n), v[1],
                                per_element(as.numeric(v[2]), m), g[1],
                                per_element(as.numeric(g[2]), m),
                                format_ratio(as.numeric(g[2]) / as.numeric(v[2]))))
    }
  }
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
picture_cases <- c(intersect(cases, c("points", "spheres", "surface", "translucent", "memory")),
                   unlist(lapply(scaling, function(k) sprintf("scale-%s-%s", k, scale_key(scale_sizes[[k]])))))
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

# ---- README's table: replaced between its markers, never edited by hand ------
readme_table <- function() {
  label <- c(points = "1e6 points", spheres = "1e4 spheres, own radius and colour",
             surface = "500x500 lit surface", translucent = "the same at alpha 0.5 (exact)",
             orbit = "360 volcano frames with a PNG each", open = "device open to first snapshot")
  key <- c(points = "total", spheres = "total", surface = "total", translucent = "total",
           orbit = "frames", open = "open")
  out <- c(sprintf("Measured by `%s` (%s; load average %s at the start), %d repetitions:",
                   command, format(started, "%Y-%m-%d"),
                   paste(strsplit(load_start, " ")[[1]][1:3], collapse = ", "), reps),
           sprintf("median (least–largest) of build, first render, re-render after a 1° turn and PNG, on %s.",
                   machine),
           "", "| case | rglvtk | raw VTK | rgl | rgl / rglvtk |", "|---|---:|---:|---:|---:|")
  for (case in intersect(names(label), cases)) {
    r <- table[table$case == case & table$key == key[[case]], ]
    out <- c(out, sprintf("| %s | %s | %s | %s | %s |", label[[case]],
                          format_value(r$rglvtk, r$rglvtk_min, r$rglvtk_max, r$phase),
                          format_value(r$rawvtk, r$rawvtk_min, r$rawvtk_max, r$phase),
                          format_value(r$rgl, r$rgl_min, r$rgl_max, r$phase), format_ratio(r$rgl_over)))
  }
  if ("memory" %in% cases) {
    r <- table[table$case == "memory", ]
    out <- c(out, "", sprintf("Peak memory for 1e7 points beyond R's vectors: rglvtk %s, raw VTK %s, rgl %s.",
                              format_one(r$rglvtk, r$phase), format_one(r$rawvtk, r$phase),
                              format_one(r$rgl, r$phase)))
  }
  out
}
if (!identical(readme, "none")) {
  start_marker <- "<!-- bench.R: README table -->"
  end_marker <- "<!-- bench.R: end of README table -->"
  text <- readLines(readme)
  a <- match(start_marker, text)
  b <- match(end_marker, text)
  if (is.na(a) || is.na(b) || b < a) {
    warning(readme, " has no bench.R markers; its table was not written")
  } else {
    writeLines(c(text[seq_len(a)], readme_table(), text[b:length(text)]), readme)
    message("README table written to ", readme)
  }
}
message(sprintf("pictures in %s; results in %s; the run took %.1f minutes", out_dir, out_md,
                as.numeric(Sys.time() - started, units = "mins")))
