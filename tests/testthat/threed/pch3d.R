# Symbols 0 to 25 facing the viewer, outlined and filled, and characters.
set.seed(1)  # rgl triangulates the filled symbols at random
i <- 0:25
x <- i %% 5; y <- rep(0, 26); z <- i %/% 5
pch3d(x, y, z, pch = i, bg = "gray", color = rainbow(26), cex = 1.5)
pch3d(x + 6, y, z, pch = i + 65, color = "blue")
