# Thesis section 6.2.1: estimating animal abundance. The sample density as a
# landscape (rivers where it is zero), the groups as spheres: radius = group
# size, colour = sex (red female, blue male), alpha = exposure. The data are
# simulated.
# Usage: Rscript animal-abundance.R [output.png]
library(rglvtk)
out <- commandArgs(trailingOnly = TRUE)
out <- if (length(out)) out[1] else "animal-abundance.png"
set.seed(42)
if (rgl.cur() == 0) rgl.open(width = 640, height = 480)

# Density of sightings: a few hills, cut to zero along two winding rivers.
grid <- seq(0, 10, length.out = 120)
hills <- cbind(x = c(2.5, 7, 5, 8), z = c(3, 2.5, 7, 7.5), h = c(1, 0.8, 1.2, 0.6),
               s = c(1.6, 1.2, 1.8, 1))
density <- outer(grid, grid, function(x, z) {
  d <- 0
  for (k in seq_len(nrow(hills))) {
    d <- d + hills[k, "h"] * exp(-((x - hills[k, "x"])^2 + (z - hills[k, "z"])^2) /
                                  (2 * hills[k, "s"]^2))
  }
  d
})
river1 <- abs(outer(grid, grid, function(x, z) z - 5 - 1.2 * sin(x * 0.9)))
river2 <- abs(outer(grid, grid, function(x, z) x - 4.5 - 0.8 * cos(z * 1.1)))
density[river1 < 0.35 | (river2 < 0.3 & outer(grid, grid, function(x, z) z) < 5.2)] <- 0
height <- 2 * density
palette <- grDevices::terrain.colors(60)
colours <- ifelse(density == 0, "#3A6FB0", palette[cut(height, 60)])

# Groups where the density is high: position, size, sex, exposure.
n <- 45
cells <- sample(length(density), n, prob = density^2)
gx <- grid[(cells - 1) %% length(grid) + 1]
gz <- grid[(cells - 1) %/% length(grid) + 1]
size <- rpois(n, 4) + 1
female <- runif(n) < 0.55
exposure <- runif(n, 0.25, 1)

rgl.clear()
rgl.clear("lights")
rgl.light(theta = 30, phi = 45, specular = "grey25")
rgl.light(theta = -100, phi = 20, diffuse = "grey35", specular = "black")
rgl.bg(color = "#202830")
rgl.surface(grid, grid, height, color = colours, specular = "grey10")
rgl.spheres(gx, height[cells] + 0.05 * sqrt(size) + 0.1, gz, radius = 0.05 * sqrt(size) + 0.05,
            color = ifelse(female, "red", "blue"), alpha = exposure)
rgl.viewpoint(theta = 20, phi = 40, fov = 40)
rgl.snapshot(out)
