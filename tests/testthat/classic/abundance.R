# After rgl 0.64-13 demo/abundance.r (animal abundance, Oleg Nenadic and Daniel Adler).
# The demo read a terrain and a simulated population from data files; this script makes
# its own with set.seed: a 100 x 100 height field of smooth hills with a lake (height 0)
# and 100 animals with position, size, sex and age.
# Exercises: rgl.clear() of shapes, type = "lights" and type = "bbox"; rgl.bg(color =
# "gray") then rgl.bg(col = "#cccccc"); the headlight rgl.light(); rgl.surface(x, z, y)
# with y a matrix, one colour per vertex, the partial spec = "#000000", ambient =
# "#333333" and back = "lines"; 100 single rgl.spheres calls with col = and alpha =.

rgl.clear()
rgl.clear(type = "lights")
rgl.clear(type = "bbox")
rgl.bg(color = "gray")
rgl.light()

set.seed(20031)

# The terrain: a sum of Gaussian hills over the 100 x 100 grid, a flat lake cut out.
grid <- expand.grid(i = 1:100, j = 1:100)
hills <- data.frame(i = runif(9, 5, 95), j = runif(9, 5, 95), h = runif(9, 2, 8),
                    w = runif(9, 8, 20))
height <- rep(1.5, nrow(grid))
for (k in seq_len(nrow(hills))) {
  d2 <- (grid$i - hills$i[k])^2 + (grid$j - hills$j[k])^2
  height <- height + hills$h[k] * exp(-d2 / (2 * hills$w[k]^2))
}
terrain <- matrix(height, 100, 100)
lake <- (grid$i - 25)^2 + (grid$j - 70)^2 < 12^2
terrain[lake] <- 0

# Colours by height from terrain.colors, as the demo: a square-root scale, blue water.
zlim <- range(terrain)
colorlut <- terrain.colors(82)
col1 <- colorlut[9 * sqrt(3.6 * (terrain - zlim[1]) + 2)]
col1[terrain == 0] <- "#0000FF"

rgl.surface(1:100, seq(1, 60, length.out = 100), terrain, col = col1, spec = "#000000",
            ambient = "#333333", back = "lines")
rgl.bg(col = "#cccccc")

# The animals: x along the first grid axis (1..100), z along the second (0..60), a size
# class, sex (0 male, 1 female) and an age that makes old animals fainter.
n <- 100
pop <- cbind(x = pmin(pmax(rnorm(n, 62, 22), 1.01), 99.9), z = runif(n, 0.2, 59.9),
             size = rpois(n, 3) + 1, sex = rbinom(n, 1, 0.35), age = runif(n, 3, 9))
col2 <- ifelse(pop[, "sex"] == 0, "#3333ff", "#ff3333")
for (i in seq_len(n)) {
  ground <- terrain[ceiling(pop[i, "x"]), ceiling(pop[i, "z"] * 10 / 6)]
  rgl.spheres(pop[i, "x"], ground + 0.5, pop[i, "z"], radius = 0.2 * pop[i, "size"],
              col = col2[i], alpha = 1 - pop[i, "age"] / 10)
}
