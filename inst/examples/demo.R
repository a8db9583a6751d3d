# The demo picture: Maunga Whau (R's volcano data) as a lit surface with
# spheres and a label, rendered offscreen and written as PNG.
# Usage: Rscript demo.R [output.png]
library(rglvtk)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "demo.png"

y <- 2 * datasets::volcano          # heights, exaggerated
x <- 10 * seq_len(nrow(y))          # 10 m grid
z <- 10 * seq_len(ncol(y))
colours <- grDevices::terrain.colors(64)[cut(y, 64)]

rgl.open(width = 640, height = 480, offscreen = TRUE)
rgl.clear("lights")
rgl.light(theta = 40, phi = 50, specular = "grey30")
rgl.light(theta = -120, phi = 15, diffuse = "grey40", specular = "black")
rgl.surface(x, z, y, color = colours, specular = "grey15", shininess = 30)
set.seed(7)
n <- 25
rgl.spheres(runif(n, 100, 800), max(y) + runif(n, 20, 160), runif(n, 60, 560),
            radius = runif(n, 8, 22), color = grDevices::hcl.colors(n, "Zissou 1"))
rgl.texts(430, max(y) + 220, 310, "Maunga Whau \u2014 volcano", color = "white")
rgl.viewpoint(theta = 25, phi = 30, fov = 50)
rgl.snapshot(out)
rgl.quit()
cat("wrote", normalizePath(out), "\n")
