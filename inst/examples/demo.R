# The demo picture: renders an RGL scene offscreen and writes it as PNG.
# Usage: Rscript demo.R [output.png]
library(rglvtk)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "demo.png"

rgl.open(width = 512, height = 512, offscreen = TRUE)
rgl.snapshot(out)
rgl.quit()
cat("wrote", normalizePath(out), "\n")
