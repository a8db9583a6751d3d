# Thesis section 6.2.3: a round flight around the volcano of example(rgl.surface).
# Usage: Rscript round-flight.R [output.png]   (the last frame is written)
library(rglvtk)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "round-flight.png"

example(rgl.surface, package = "rglvtk", echo = FALSE)
started <- Sys.time()
for (i in 1:360) {
  rgl.viewpoint(i, i * (60 / 360), interactive = FALSE)
}
cat(sprintf("360 viewpoints in %.1f s\n", as.numeric(difftime(Sys.time(), started, units = "secs"))))
rgl.snapshot(out)
