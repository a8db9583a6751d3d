# How text labels scale: add, first snapshot, pop, close and exit for 1e3,
# 1e4 and 1e5 labels (issue 22).
#
#   Rscript inst/bench/labels.R [--sizes=1e3,1e4,1e5] [--reps=3]
#                               [--remove-max=1e5: skip pop/close/exit above this]
#                               [--kind=distinct|same]
#
# Each size runs in a fresh R process of its own, so that the memory one size
# leaves behind (R's heap, VTK's caches) is not charged to the next; medians
# over `reps` such processes are printed. Labels are "1", "2", ... (every
# label its own string, as when every point of a data set is labelled) or,
# with --kind=same, one string for all. The window is 512 x 512, offscreen.
#
# Columns (seconds, MB):
#   add       rgl.texts() of n labels
#   snapshot  the first rgl.snapshot() after it (builds what the GPU draws)
#   again     a second snapshot after a turn of the view
#   rss       the process's VmRSS after the first snapshot; base is VmRSS of
#             the same process with the device open and an empty snapshot taken
#   pop       rgl.pop() of the labels
#   close     rgl.close() of a device holding them (labels added again)
#   exit      leaving R with them open (the finaliser closes the device),
#             from q() to the process's end
options(warn = 1)
arg_value <- function(name, default) {
  hit <- grep(sprintf("^--%s=", name), commandArgs(TRUE), value = TRUE)
  if (length(hit)) sub(sprintf("^--%s=", name), "", hit[[1]]) else default
}

child <- Sys.getenv("RGLVTK_LABEL_BENCH_CHILD")
if (nzchar(child)) {
  # ---- one size, in its own process ----------------------------------------
  n <- as.numeric(child)
  kind <- Sys.getenv("RGLVTK_LABEL_BENCH_KIND", "distinct")
  remove <- Sys.getenv("RGLVTK_LABEL_BENCH_REMOVE") == "1"
  suppressPackageStartupMessages(library(rglvtk))
  rss <- function() {
    line <- grep("^VmRSS:", readLines("/proc/self/status"), value = TRUE)
    as.numeric(gsub("[^0-9]", "", line)) / 1024
  }
  out <- function(...) cat(sprintf(...), "\n", sep = "", file = stdout())
  png <- tempfile(fileext = ".png")
  set.seed(1)
  x <- runif(n); y <- runif(n); z <- runif(n)
  text <- if (kind == "same") rep("label", n) else as.character(seq_len(n))
  rgl.open(width = 512, height = 512, offscreen = TRUE)
  rgl.snapshot(png)
  invisible(gc())
  out("base %.1f", rss())
  out("add %.4f", system.time(rgl.texts(x, y, z, text, color = "white"))[["elapsed"]])
  out("snapshot %.4f", system.time(rgl.snapshot(png))[["elapsed"]])
  out("rss %.1f", rss())
  rgl.viewpoint(theta = 30, phi = 20)
  out("again %.4f", system.time(rgl.snapshot(png))[["elapsed"]])
  if (remove) {
    out("pop %.4f", system.time(rgl.pop())[["elapsed"]])
    rgl.texts(x, y, z, text, color = "white")
    rgl.snapshot(png)
    out("close %.4f", system.time(rgl.close())[["elapsed"]])
    rgl.open(width = 512, height = 512, offscreen = TRUE)
    rgl.texts(x, y, z, text, color = "white")
    rgl.snapshot(png)
  }
  out("quit %.6f", as.numeric(Sys.time()))
  q("no")
}

# ---- the driver --------------------------------------------------------------
sizes <- as.numeric(strsplit(arg_value("sizes", "1e3,1e4,1e5"), ",")[[1]])
reps <- as.integer(arg_value("reps", "3"))
remove_max <- as.numeric(arg_value("remove-max", "1e5"))
kind <- arg_value("kind", "distinct")
stopifnot(all(is.finite(sizes)), reps >= 1, kind %in% c("distinct", "same"))
script <- local({
  file_arg <- grep("^--file=", commandArgs(FALSE), value = TRUE)
  normalizePath(sub("^--file=", "", file_arg[[1]]))
})

run_one <- function(n) {
  remove <- n <= remove_max
  env <- c(sprintf("RGLVTK_LABEL_BENCH_CHILD=%s", format(n, scientific = FALSE)),
           sprintf("RGLVTK_LABEL_BENCH_KIND=%s", kind),
           sprintf("RGLVTK_LABEL_BENCH_REMOVE=%d", as.integer(remove)))
  lines <- system2(file.path(R.home("bin"), "Rscript"), c("--vanilla", shQuote(script)),
                   env = env, stdout = TRUE, stderr = FALSE)
  end <- as.numeric(Sys.time())
  vals <- list()
  for (l in grep("^[a-z]+ [-0-9.e+]+$", lines, value = TRUE)) {
    parts <- strsplit(l, " ")[[1]]
    vals[[parts[1]]] <- as.numeric(parts[2])
  }
  if (!is.null(vals$quit)) {
    # Process end, minus the pipe's own latency (negligible): the exit.
    vals$exit <- if (remove) end - vals$quit else NA
    vals$quit <- NULL
  }
  vals
}

cols <- c("add", "snapshot", "again", "base", "rss", "pop", "close", "exit")
rows <- lapply(sizes, function(n) {
  runs <- lapply(seq_len(reps), function(i) run_one(n))
  med <- vapply(cols, function(k) {
    v <- unlist(lapply(runs, `[[`, k))
    if (length(v)) stats::median(v) else NA_real_
  }, numeric(1))
  c(n = n, med)
})
tab <- as.data.frame(do.call(rbind, rows))
cat(sprintf("rglvtk %s, %s labels, medians of %d process(es); seconds, MB\n",
            as.character(utils::packageVersion("rglvtk")), kind, reps))
fmt <- tab
fmt$n <- format(tab$n, scientific = TRUE)
for (k in c("add", "snapshot", "again", "pop", "close", "exit")) {
  fmt[[k]] <- ifelse(is.na(tab[[k]]), "-", sprintf("%.3f", tab[[k]]))
}
for (k in c("base", "rss")) fmt[[k]] <- ifelse(is.na(tab[[k]]), "-", sprintf("%.0f", tab[[k]]))
print(fmt, row.names = FALSE)
