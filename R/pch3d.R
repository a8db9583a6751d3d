#' Plotting symbols as base graphics draws them
#'
#' `pch3d()` draws the symbols of [graphics::points()]'s `pch` at points in
#' 3D: `0` to `25` as shapes that face the viewer (3D sprites of lines and
#' filled polygons, see [sprites3d()], so they grow and shrink with the
#' scene), and characters (a `pch` of 32 to 255, or a single character) as
#' [text3d()] labels of fixed size. `21` to `25` are outlined in `color` and
#' filled with `bg`. One shape is drawn for each combination of symbol,
#' colour and fill, and one for all the characters.
#'
#' Without `radius` the symbols' size is `cex / 8` of the data's average
#' range (the root mean square of the ranges of x, y and z, as rgl sizes
#' them); give `radius` for a size in data units. `pch = "."` is drawn as a
#' character; [points3d()] draws small dots.
#'
#' @param x,y,z The points, as [grDevices::xyz.coords()] takes them.
#' @param pch The symbols: whole numbers (0 to 25, 32 to 255) or single
#'   characters, recycled to the points.
#' @param bg The fill colours of symbols 21 to 25.
#' @param cex The symbols' relative size.
#' @param radius The symbols' size in data units.
#' @param color The symbols' colours.
#' @param lit Whether the symbols are lit.
#' @param ... Other material properties.
#' @return The ids of the shapes drawn, invisibly.
#' @seealso [points3d()], [text3d()], [plot3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 300, 300))
#' i <- 0:25
#' x <- i %% 5; y <- rep(0, 26); z <- i %/% 5
#' pch3d(x, y, z, pch = i, bg = "gray", color = rainbow(26))
#' text3d(x, y, z + 0.3, i)
#' pch3d(x + 5, y, z, pch = i + 65)
#' close3d()
#' @export
pch3d <- function(x, y = NULL, z = NULL, pch = 1, bg = material3d("color")[1], cex = 1, radius,
                  color = "black", lit = FALSE, ...) {
  xyz <- check_xyz(x, y, z)
  pts <- cbind(xyz$x, xyz$y, xyz$z)
  n <- nrow(pts)
  if (!length(pch) || anyNA(pch) || !(is.numeric(pch) || is.character(pch))) {
    stop_arg("pch", "must be symbol numbers or characters, without NA")
  }
  if (is.numeric(pch) && (any(pch != round(pch)) || any(!(pch %in% c(0:25, 32:255))))) {
    stop_arg("pch", "must be numbers from 0 to 25 or 32 to 255, or characters")
  }
  cex <- check_number(cex, "cex", min = 0)
  if (!missing(radius)) radius <- check_number(radius, "radius", min = 0)
  check_flag(lit, "lit")
  colour_strings(color, "color")
  colour_strings(bg, "bg")
  material3d_merged(...)
  if (!n) return(invisible(structure(integer(), class = "rglId")))
  pch <- rep_len(pch, n)
  color <- rep_len(color, n)
  bg <- rep_len(bg, n)
  if (missing(radius)) {
    ranges <- apply(pts, 2, function(v) diff(range(v, na.rm = TRUE)))
    radius <- sqrt(sum(ranges^2) / 3) * cex / 8
  }
  # The shapes are drawn in their own x-y plane and seen through this
  # matrix: turned a quarter about x from rgl's default view, they face the
  # viewer upright.
  facing <- rotate3d(getr3dDefaults("userMatrix"), pi / 2, 1, 0, 0)
  symbol <- is.numeric(pch) & pch <= 25
  if (is.character(pch)) symbol <- rep(FALSE, n)
  old <- par3d(skipRedraw = TRUE)
  on.exit(par3d(old))
  ids <- integer()
  ok <- FALSE
  on.exit(if (!ok) undraw(ids), add = TRUE, after = FALSE)
  if (any(symbol)) {
    fill_bg <- ifelse(pch %in% 21:25, bg, bg[1])
    key <- paste(pch, color, fill_bg, sep = "\r")
    for (k in unique(key[symbol])) {
      at <- which(key == k & symbol)
      p <- pch[at[1]]
      ids <- c(ids, pch_sprite(pts[at, , drop = FALSE], p, color[at[1]], fill_bg[at[1]],
                               radius, facing, lit, ...))
    }
  }
  if (any(!symbol)) {
    chars <- if (is.numeric(pch)) {
      vapply(pch[!symbol], function(code) rawToChar(as.raw(code)), "")
    } else {
      substr(pch[!symbol], 1, 1)
    }
    if (is.numeric(pch)) Encoding(chars) <- "latin1"
    ids <- c(ids, text3d(pts[!symbol, , drop = FALSE], texts = enc2utf8(chars), cex = cex,
                         color = color[!symbol], ...))
  }
  ok <- TRUE
  invisible(lowlevel(ids))
}

# The outline of a basic symbol (as points() draws it, in a unit of the
# symbol's size) as an n x 3 matrix in the x-y plane; rows of NA separate
# the strokes of the crosses.
pch_outline <- function(p) {
  ring <- function(start, k) {
    theta <- seq(start, start + 2 * pi, length.out = k + 1L)
    cbind(cos(theta), sin(theta), 0)
  }
  strokes <- function(start) {
    theta <- start + c(0, pi, pi / 2, 3 * pi / 2)
    rbind(cbind(cos(theta[1:2]), sin(theta[1:2]), 0), NA,
          cbind(cos(theta[3:4]), sin(theta[3:4]), 0))
  }
  switch(as.character(p),
    square = ring(pi / 4, 4),
    circle = ring(0, 16) * sqrt(0.75),
    up = ring(pi / 2, 3),
    down = ring(3 * pi / 2, 3),
    plus = strokes(0),
    cross = strokes(pi / 4),
    diamond = ring(0, 4),
    small_down = cbind(c(0, -1, 1, 0), c(1, -1, -1, 1), 0) * sqrt(0.5))
}

# What symbol `p` is made of: lines (strokes), a filled shape, or both.
pch_parts <- function(p) {
  o <- pch_outline
  join <- function(a, b) rbind(a, NA, b)
  switch(as.character(p),
    "0" = list(lines = o("square")), "1" = list(lines = o("circle")),
    "2" = list(lines = o("up")), "3" = list(lines = o("plus")),
    "4" = list(lines = o("cross")), "5" = list(lines = o("diamond")),
    "6" = list(lines = o("down")),
    "7" = list(lines = join(o("square"), o("cross"))),
    "8" = list(lines = join(o("plus"), o("cross"))),
    "9" = list(lines = join(o("plus"), o("diamond"))),
    "10" = list(lines = join(o("circle"), o("plus") * sqrt(0.75))),
    "11" = list(lines = join(o("up"), o("down"))),
    "12" = list(lines = join(o("square"), o("plus") * sqrt(0.5))),
    "13" = list(lines = join(o("circle"), o("cross"))),
    "14" = list(lines = join(o("square"), o("small_down"))),
    "15" = list(fill = o("square")), "16" = list(fill = o("circle")),
    "17" = list(fill = o("up")), "18" = list(fill = o("diamond") / sqrt(2)),
    "19" = list(fill = o("circle")), "20" = list(fill = o("circle") * (2 / 3)),
    "21" = list(outline = o("circle")), "22" = list(outline = o("square")),
    "23" = list(outline = o("diamond")), "24" = list(outline = o("up")),
    "25" = list(outline = o("down")))
}

# One sprite shape of symbol `p` at every point of `pts`.
pch_sprite <- function(pts, p, color, bg, radius, facing, lit, ...) {
  parts <- pch_parts(p)
  # A polygon's last point repeats its first: polygon3d() takes each once.
  open_ring <- function(s) s[-nrow(s), , drop = FALSE]
  make <- function() {
    ids <- integer()
    if (!is.null(parts$lines)) ids <- c(ids, lines3d(parts$lines * radius, color = color, lit = lit, ...))
    if (!is.null(parts$fill)) {
      ids <- c(ids, polygon3d(open_ring(parts$fill) * radius, color = color, lit = lit, random = FALSE, ...))
    }
    if (!is.null(parts$outline)) {
      ids <- c(ids, lines3d(parts$outline * radius, color = color, lit = lit, ...))
      ids <- c(ids, polygon3d(open_ring(parts$outline) * radius, color = bg, lit = lit, random = FALSE, ...))
    }
    ids
  }
  sprites3d(pts, shapes = make(), userMatrix = facing)
}
