# The demo picture: Maunga Whau (R's volcano data) as lit, coloured quads,
# rendered offscreen and written as PNG.
# Usage: Rscript demo.R [output.png]
library(rglvtk)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "demo.png"

z <- datasets::volcano * 1.5              # heights (metres, exaggerated)
x <- 10 * seq_len(nrow(z))                # 10 m grid
y <- 10 * seq_len(ncol(z))
# One quad per grid cell, counter-clockwise seen from above.
i <- rep(seq_len(nrow(z) - 1), ncol(z) - 1)
j <- rep(seq_len(ncol(z) - 1), each = nrow(z) - 1)
ci <- cbind(i, i + 1, i + 1, i)
cj <- cbind(j, j, j + 1, j + 1)
corner <- function(v) as.vector(t(matrix(v, ncol = 4)))  # quad by quad, corner by corner
qx <- corner(x[ci])
qz <- -corner(y[cj])                      # the grid's y runs away from the viewer
qy <- corner(z[cbind(as.vector(ci), as.vector(cj))])
palette <- grDevices::terrain.colors(64)
band <- cut(qy, 64, labels = FALSE)

rgl.open(width = 640, height = 480, offscreen = TRUE)
rgl.clear("lights")
rgl.light(theta = 30, phi = 40, specular = "grey20")
rgl.light(theta = -120, phi = 10, diffuse = "grey35", specular = "black")
rgl.quads(qx, qy, qz, color = palette[band], specular = "grey10", shininess = 20)
set.seed(42)
n <- 60
rgl.points(runif(n, min(x), max(x)), max(z) + runif(n, 20, 80), -runif(n, min(y), max(y)),
           color = "white", size = 3, lit = FALSE)
rgl.snapshot(out)
rgl.quit()
cat("wrote", normalizePath(out), "\n")
