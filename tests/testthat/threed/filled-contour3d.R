# Filled contours of z over the volcano, replacing the surface.
z <- 2 * volcano[seq(1, 87, by = 2), seq(1, 61, by = 2)]
x <- 20 * seq_len(nrow(z))
y <- 20 * seq_len(ncol(z))
id <- persp3d(x, y, z, aspect = "iso", axes = FALSE, box = FALSE, xlab = "", ylab = "",
              zlab = "", polygon_offset = 1)
filledContour3d(id, nlevels = 10, replace = TRUE)
