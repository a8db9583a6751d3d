# Renders the README's gallery into man/figures/ (run from the checkout's top).
library(rglvtk)
options(rglvtk.display = "private")
dir <- file.path("man", "figures")
dir.create(dir, showWarnings = FALSE, recursive = TRUE)
w <- 400; h <- 300
ex <- file.path("inst", "examples")
run <- function(script, out) {
  rgl.open(w, h)
  source(file.path(ex, script), local = list2env(list(commandArgs = function(...) out)))
  rgl.quit()
}
run("kernel-smoothing.R", file.path(dir, "kernel-smoothing.png"))
run("animal-abundance.R", file.path(dir, "animal-abundance.png"))

rgl.open(w, h)
example(rgl.surface, package = "rglvtk", echo = FALSE)
rgl.snapshot(file.path(dir, "volcano.png"))
rgl.quit()

rgl.open(w, h)
set.seed(2)
rgl.bg(color = c("grey12", "steelblue"), sphere = TRUE, fogtype = "exp", lit = FALSE)
rgl.spheres(rnorm(60), rnorm(60), rnorm(60), radius = runif(60, 0.08, 0.25),
            color = grDevices::hcl.colors(60, "Spectral"))
rgl.bbox(color = c("#334466", "white"), xunit = 1, yunit = 1, zunit = 1, lit = FALSE)
rgl.viewpoint(theta = 35, phi = 25, fov = 45)
rgl.snapshot(file.path(dir, "spheres-bbox-fog.png"))
rgl.quit()

rgl.open(w, h)
rgl.clear("lights")
rgl.light(theta = 20, phi = 60)
x <- seq(-1, 1, length.out = 40)
for (k in 1:3) {
  rgl.surface(x, x, outer(x, x, function(a, b) 0.35 * sin(3 * a + 2 * k) * cos(2 * b)),
              color = c("red", "green", "blue")[k], alpha = 0.5, specular = "grey30")
}
rgl.texts(0, 0.75, 0, "exact translucency: depth peeling", color = "white")
rgl.viewpoint(theta = 25, phi = 30)
rgl.snapshot(file.path(dir, "translucency.png"))
rgl.quit()
# rgl 1.x's *3d API: plot3d() and persp3d() as rgl's help pages draw them.
open3d(windowRect = c(0, 0, w, h))
set.seed(1)
x <- sort(rnorm(1000))
y <- rnorm(1000)
z <- rnorm(1000) + atan2(x, y)
plot3d(x, y, z, col = rainbow(1000))
snapshot3d(file.path(dir, "plot3d.png"))
close3d()

open3d(windowRect = c(0, 0, w, h))
x <- seq(-10, 10, length.out = 20)
f <- function(x, y) { r <- sqrt(x^2 + y^2); 10 * sin(r) / r }
z <- outer(x, x, f)
z[is.na(z)] <- 1
persp3d(x, x, z, aspect = c(1, 1, 0.5), col = "lightblue", xlab = "X", ylab = "Y",
        zlab = "Sinc( r )", polygon_offset = 1)
persp3d(x, x, z, front = "lines", back = "lines", lit = FALSE, add = TRUE)
snapshot3d(file.path(dir, "persp3d.png"))
close3d()

cat("gallery written to", dir, "\n")
