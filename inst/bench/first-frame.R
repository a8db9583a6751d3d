# The first frame and the memory of rglvtk alone, as bench.R times them
# (bench-case.R, each repetition in a fresh process), with min / median / max
# and the machine's load:
#
#   Rscript inst/bench/first-frame.R [--reps=5] [--data=DIR]
#                                    [--cases=surface,points,memory,open]
#                                    [--libs=LIB1,LIB2: builds to compare, interleaved]
#
# DIR holds bench.R's data (bench.R --work=DIR keeps it); it is written
# there, with bench.R's seeds, when missing.
args <- commandArgs(trailingOnly = TRUE)
opt <- function(name, default) {
  hit <- grep(paste0("^--", name, "="), args, value = TRUE)
  if (length(hit)) sub("^[^=]*=", "", hit[[1]]) else default
}
reps <- as.integer(opt("reps", "5"))
data_dir <- opt("data", file.path(tempdir(), "rglvtk-first-frame"))
cases <- strsplit(opt("cases", "surface,points,memory"), ",")[[1]]
libs <- strsplit(opt("libs", Sys.getenv("R_LIBS")), ",")[[1]]
if (!length(libs)) libs <- ""
bench_dir <- local({
  file <- sub("^--file=", "", grep("^--file=", commandArgs(FALSE), value = TRUE)[1])
  dirname(normalizePath(file))
})
out_dir <- file.path(tempdir(), "rglvtk-first-frame-out")
dir.create(data_dir, showWarnings = FALSE, recursive = TRUE)
dir.create(out_dir, showWarnings = FALSE, recursive = TRUE)

source(file.path(bench_dir, "bench-data.R"))
if (!file.exists(file.path(data_dir, "memory-z.bin"))) write_data(data_dir)

run <- function(case, lib) {
  out <- system2(file.path(R.home("bin"), "Rscript"), env = paste0("R_LIBS=", shQuote(lib)),
                 c("--vanilla", file.path(bench_dir, "bench-case.R"), "rglvtk", case, data_dir, out_dir),
                 stdout = TRUE, stderr = TRUE)
  values <- grep("^[a-z]+=[-0-9.e]+$", out, value = TRUE)
  stats::setNames(as.numeric(sub(".*=", "", values)), sub("=.*", "", values))
}
load <- function() scan("/proc/loadavg", quiet = TRUE, n = 1)

cpu <- sub(".*: ", "", grep("^model name", readLines("/proc/cpuinfo"), value = TRUE)[1])
cat(sprintf("%d reps per case and build; %s, %d cores\n", reps, cpu, parallel::detectCores()))
for (case in cases) {
  loads <- numeric(0)
  results <- vector("list", length(libs))
  for (i in seq_len(reps)) {
    for (k in seq_along(libs)) {
      loads <- c(loads, load())
      results[[k]] <- rbind(results[[k]], run(case, libs[[k]]))
    }
  }
  fmt <- function(v, scale, unit) {
    sprintf("%.0f / %.0f / %.0f %s", scale * min(v), scale * stats::median(v), scale * max(v), unit)
  }
  for (k in seq_along(libs)) {
    lib <- libs[[k]]
    m <- results[[k]]
    label <- if (nzchar(lib)) lib else "(default library)"
    if (case == "memory") {
      cat(sprintf("%-8s %s: peak RSS growth (min / median / max) %s\n", case, label,
                  fmt(m[, "bytes"] / 1e7, 1, "B/pt")))
    } else if (case == "open") {
      cat(sprintf("%-8s %s: open to first snapshot (min / median / max) %s\n", case, label,
                  fmt(m[, "open"], 1000, "ms")))
    } else {
      for (phase in c("render", "turn")) {
        cat(sprintf("%-8s %s: %-6s (min / median / max) %s\n", case, label, phase,
                    fmt(m[, phase], 1000, "ms")))
      }
    }
  }
  cat(sprintf("%-8s load average during the runs: %.1f to %.1f\n", case, min(loads), max(loads)))
}
