# Compares a rendered picture with a reference rendered by rgl, the way a person would:
# are the same shapes in the same places, in the same colours, with the same lit and
# dark sides? Font shapes, anti-aliasing and small shading differences must not count.
#
# Four numbers, each with a limit (classic_limits()):
#   mask_iou      The background colour is the commonest colour on the reference's border.
#                 Pixels that differ from it by more than `bg_tol` form each picture's
#                 foreground mask. Both masks are widened by `blob` pixels (so that glyphs
#                 and thin lines become blobs whose outline does not depend on the font or
#                 the rasteriser), then a pixel of either mask counts as matched when the
#                 other mask has a pixel within `reach` pixels. mask_iou is the matched
#                 share of the union of the masks: 1 is the same silhouette, a missing or
#                 moved shape lowers it by its share of the foreground.
#   colour_match  Of the pixels of the union of the (unwidened) masks, the share whose
#                 colour is found in the other picture within `reach` pixels, to within
#                 `colour_tol` in every channel, both ways. Catches thin shapes in the
#                 wrong colour, which block means dilute.
#   block_mad     Mean absolute difference, over channels and over the means of 8 x 8
#                 blocks, in 0..255: the overall shading, insensitive to edges.
#   block_outliers Share of blocks whose mean differs by more than `block_tol` in some
#                 channel: a dark side where the reference is lit, a wrong colour.
# The verdict is "match" when all four are within their limits.

classic_limits <- function() {
  list(bg_tol = 12, blob = 2, reach = 2, colour_tol = 40, block = 8, block_tol = 60,
       min_iou = 0.90, min_colour_match = 0.85, max_block_mad = 12,
       max_block_outliers = 0.02)
}

# A picture as a numeric array [row, column, channel] of RGB in 0..255.
as_picture <- function(x) {
  if (is.character(x)) x <- png::readPNG(x) * 255
  if (length(dim(x)) == 2) x <- array(x, c(dim(x), 3))
  if (dim(x)[3] == 2) x <- x[, , c(1, 1, 1)]
  if (dim(x)[3] == 4) x <- x[, , 1:3]
  x[, , 1:3, drop = FALSE]
}

# The commonest colour on the picture's outer border of `width` pixels.
border_colour <- function(img, width = 2) {
  h <- dim(img)[1]
  w <- dim(img)[2]
  edge <- matrix(FALSE, h, w)
  edge[c(seq_len(width), h - seq_len(width) + 1), ] <- TRUE
  edge[, c(seq_len(width), w - seq_len(width) + 1)] <- TRUE
  rgb <- round(cbind(img[, , 1][edge], img[, , 2][edge], img[, , 3][edge]))
  key <- rgb[, 1] * 65536 + rgb[, 2] * 256 + rgb[, 3]
  top <- as.numeric(names(which.max(table(key))))
  c(top %/% 65536, (top %/% 256) %% 256, top %% 256)
}

foreground_mask <- function(img, bg, tol) {
  abs(img[, , 1] - bg[1]) > tol | abs(img[, , 2] - bg[2]) > tol | abs(img[, , 3] - bg[3]) > tol
}

# Moves a matrix by (dr, dc) cells, filling with `fill`.
shift_matrix <- function(m, dr, dc, fill) {
  h <- nrow(m)
  w <- ncol(m)
  out <- matrix(fill, h, w)
  if (abs(dr) >= h || abs(dc) >= w) return(out)
  rows_to <- max(1, 1 + dr):min(h, h + dr)
  cols_to <- max(1, 1 + dc):min(w, w + dc)
  out[rows_to, cols_to] <- m[rows_to - dr, cols_to - dc]
  out
}

# Widens a logical mask by k pixels (a square neighbourhood, separably).
dilate_mask <- function(m, k) {
  if (k <= 0) return(m)
  rows <- m
  for (d in seq_len(k)) rows <- rows | shift_matrix(m, d, 0, FALSE) | shift_matrix(m, -d, 0, FALSE)
  out <- rows
  for (d in seq_len(k)) out <- out | shift_matrix(rows, 0, d, FALSE) | shift_matrix(rows, 0, -d, FALSE)
  out
}

# For each pixel of `a`, the smallest largest-channel difference to a pixel of `b` within
# k pixels.
nearest_colour_diff <- function(a, b, k) {
  best <- matrix(Inf, dim(a)[1], dim(a)[2])
  for (dr in -k:k) {
    for (dc in -k:k) {
      d <- pmax(abs(a[, , 1] - shift_matrix(b[, , 1], dr, dc, Inf)),
                abs(a[, , 2] - shift_matrix(b[, , 2], dr, dc, Inf)),
                abs(a[, , 3] - shift_matrix(b[, , 3], dr, dc, Inf)))
      best <- pmin(best, d)
    }
  }
  best
}

# Means of size x size blocks, per channel: an array [block row, block column, channel].
block_means <- function(img, size) {
  h <- dim(img)[1] %/% size
  w <- dim(img)[2] %/% size
  out <- array(0, c(h, w, 3))
  rows <- rep(seq_len(h), each = size)
  cols <- rep(seq_len(w), each = size)
  for (ch in 1:3) {
    m <- img[seq_len(h * size), seq_len(w * size), ch]
    out[, , ch] <- rowsum(t(rowsum(m, rows)), cols)
    out[, , ch] <- t(out[, , ch]) / size^2
  }
  out
}

compare_with_reference <- function(img, ref, limits = classic_limits(), background = NULL) {
  img <- as_picture(img)
  ref <- as_picture(ref)
  if (!identical(dim(img), dim(ref))) {
    return(list(verdict = "differ", reasons = sprintf(
      "the picture is %d x %d, the reference %d x %d", dim(img)[2], dim(img)[1],
      dim(ref)[2], dim(ref)[1]), mask_iou = NA, colour_match = NA, block_mad = NA,
      block_outliers = NA, background = NA))
  }
  bg <- if (is.null(background)) border_colour(ref) else background
  a <- foreground_mask(img, bg, limits$bg_tol)
  b <- foreground_mask(ref, bg, limits$bg_tol)

  blob_a <- dilate_mask(a, limits$blob)
  blob_b <- dilate_mask(b, limits$blob)
  unmatched <- (blob_a & !dilate_mask(blob_b, limits$reach)) |
    (blob_b & !dilate_mask(blob_a, limits$reach))
  union <- sum(blob_a | blob_b)
  mask_iou <- if (union == 0) 1 else 1 - sum(unmatched) / union

  either <- a | b
  if (any(either)) {
    ok <- nearest_colour_diff(img, ref, limits$reach) <= limits$colour_tol &
      nearest_colour_diff(ref, img, limits$reach) <= limits$colour_tol
    colour_match <- mean(ok[either])
  } else {
    colour_match <- 1
  }

  delta <- abs(block_means(img, limits$block) - block_means(ref, limits$block))
  block_mad <- mean(delta)
  block_outliers <- mean(apply(delta, c(1, 2), max) > limits$block_tol)

  reasons <- c(
    if (mask_iou < limits$min_iou)
      sprintf("silhouettes differ: mask IoU %.3f < %.2f", mask_iou, limits$min_iou),
    if (colour_match < limits$min_colour_match)
      sprintf("colours differ: %.1f%% of the foreground matched < %.0f%%",
              100 * colour_match, 100 * limits$min_colour_match),
    if (block_mad > limits$max_block_mad)
      sprintf("shading differs: block MAD %.1f > %g", block_mad, limits$max_block_mad),
    if (block_outliers > limits$max_block_outliers)
      sprintf("%.1f%% of the 8x8 blocks differ by > %g > %.0f%%", 100 * block_outliers,
              limits$block_tol, 100 * limits$max_block_outliers))
  list(verdict = if (length(reasons) == 0) "match" else "differ", reasons = reasons,
       mask_iou = mask_iou, colour_match = colour_match, block_mad = block_mad,
       block_outliers = block_outliers, background = bg)
}

format_comparison <- function(cmp) {
  sprintf("IoU %.3f, colour match %.3f, block MAD %.1f, outlier blocks %.3f: %s",
          cmp$mask_iou, cmp$colour_match, cmp$block_mad, cmp$block_outliers, cmp$verdict)
}

# A picture of where two pictures differ: the reference dimmed to a quarter, pixels of the
# rendered picture's foreground that are not matched in colour in red, pixels of the
# reference's foreground not matched in the rendered picture in blue.
write_diff_png <- function(img, ref, file, limits = classic_limits()) {
  img <- as_picture(img)
  ref <- as_picture(ref)
  out <- ref / 4
  if (identical(dim(img), dim(ref))) {
    bg <- border_colour(ref)
    extra <- foreground_mask(img, bg, limits$bg_tol) &
      nearest_colour_diff(img, ref, limits$reach) > limits$colour_tol
    missing <- foreground_mask(ref, bg, limits$bg_tol) &
      nearest_colour_diff(ref, img, limits$reach) > limits$colour_tol
    out[, , 1][extra] <- 255
    out[, , 3][missing] <- 255
  }
  png::writePNG(out / 255, file)
  file
}

# Expects `img` (a PNG file or an array) to look like the reference PNG `ref_file`. On
# failure the picture, the reference and a diff picture are kept in one folder
# ($RGLVTK_CLASSIC_DIFFS, else /tmp/rglvtk-classic-diffs-<process id>) and the message
# gives their paths and the numbers.
expect_like_reference <- function(img, ref_file, name = basename(ref_file),
                                  limits = classic_limits()) {
  cmp <- compare_with_reference(img, ref_file, limits)
  if (cmp$verdict != "match") {
    # Outside R's session directory, which Rscript removes when it ends; one folder per
    # process, as several people may run the suite on one machine.
    dir <- Sys.getenv("RGLVTK_CLASSIC_DIFFS", file.path(
      dirname(tempdir()), paste0("rglvtk-classic-diffs-", Sys.getpid())))
    dir.create(dir, showWarnings = FALSE, recursive = TRUE)
    stem <- file.path(dir, sub("\\.png$", "", name))
    got <- paste0(stem, "-rglvtk.png")
    if (is.character(img)) file.copy(img, got, overwrite = TRUE) else
      png::writePNG(as_picture(img) / 255, got)
    file.copy(ref_file, paste0(stem, "-rgl.png"), overwrite = TRUE)
    write_diff_png(img, ref_file, paste0(stem, "-diff.png"), limits)
    msg <- sprintf("%s does not look like rgl's picture (%s)\n  %s\n  kept: %s, %s, %s",
                   name, format_comparison(cmp), paste(cmp$reasons, collapse = "; "),
                   got, paste0(stem, "-rgl.png"), paste0(stem, "-diff.png"))
  } else {
    msg <- ""
  }
  testthat::expect(cmp$verdict == "match", msg)
  invisible(cmp)
}
