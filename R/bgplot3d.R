#' Base graphics in the background of a scene, the rgl 1.x way
#'
#' rgl 1.x's `bgplot3d()`: runs `expression` on a [grDevices::png()] device
#' the size of the current subscene's viewport (times `magnify`), with
#' background `bg.color`, and shows the picture as the subscene's flat
#' background (a background of the subscene, as [bg3d()] sets one, with the
#' picture as its `texture` and no sphere: the image fills the viewport,
#' under every shape). Errors in `expression` are reported (as [try()]
#' reports them) and the background is set all the same. As in rgl, the
#' picture is a bitmap made once: it does not follow later changes of the
#' window's size. A viewport without pixels, or an expression that draws
#' nothing, gets the plain colour `bg.color`.
#'
#' `legend3d()` draws a [graphics::legend()] that way: its arguments go to
#' `legend()` on a plot region that fills the picture, with coordinates
#' from 0 to 1 in x and y; `sphere`, `fogtype`, `bg.color` and `magnify`
#' go to `bgplot3d()`.
#'
#' @param expression Plotting commands.
#' @param bg.color The picture's background colour.
#' @param magnify How much larger than the viewport the picture is drawn.
#' @param ... For `bgplot3d()`, arguments of [bg3d()] (`sphere` is
#'   `FALSE` unless given); for `legend3d()`, see Description.
#' @return The id of the background, invisibly, with attribute `"value"`:
#'   the value of `expression` (for `legend3d()`, of `legend()`).
#' @seealso [bg3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' spheres3d(0, 0, 0, radius = 1, color = "orange")
#' bgplot3d(plot(1:10, (1:10)^2, pch = 19, main = "squares"))
#' legend3d("topright", legend = c("a", "b"), pch = 16, col = c("red", "blue"))
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
bgplot3d <- function(expression, bg.color = getr3dDefaults("bg", "color"), magnify = 1, ...) {
  check_colors(bg.color, "bg.color", single = TRUE)
  magnify <- check_number(magnify, "magnify")
  if (magnify <= 0) stop_arg("magnify", "must be greater than 0")
  args <- list(...)
  if (is.null(args$sphere)) args$sphere <- FALSE
  ensure_device3d()
  viewport <- par3d("viewport")
  width <- round(magnify * viewport[["width"]])
  height <- round(magnify * viewport[["height"]])
  if (width > 0 && height > 0) {
    if (width * height > 8192^2) stop_arg("magnify", "makes a picture larger than 8192 x 8192")
    file <- tempfile(fileext = ".png")
    on.exit(unlink(file), add = TRUE)  # also when the expression fails
    grDevices::png(filename = file, width = width, height = height, bg = bg.color)
    device <- grDevices::dev.cur()
    value <- tryCatch({
      grDevices::devAskNewPage(FALSE)
      try(expression)
    }, finally = if (device %in% grDevices::dev.list()) grDevices::dev.off(device))
  }
  if (width > 0 && height > 0 && file.exists(file)) {
    # bg3d() decodes the texture into memory (the file is removed on exit);
    # nothing reads it again.
    result <- do.call(bg3d, c(list(texture = file, col = "white", lit = FALSE), args))
  } else {
    # No pixels, or an expression that drew nothing (png() then writes no file).
    if (!exists("value", inherits = FALSE)) value <- NULL
    result <- do.call(bg3d, c(list(col = bg.color), args))
  }
  invisible(structure(result, value = value))
}

#' @rdname bgplot3d
#' @export
legend3d <- function(...) {
  args <- list(...)
  to_bg <- c("sphere", "fogtype", "bg.color", "magnify")
  given <- names(args)
  if (is.null(given)) given <- rep("", length(args))
  bg_args <- args[given %in% to_bg]
  legend_args <- args[!given %in% to_bg]
  check_legend_text(legend_args)
  draw <- function() {
    old <- graphics::par(mar = c(0, 0, 0, 0))
    on.exit(graphics::par(old))
    graphics::plot(0, 0, type = "n", xlim = 0:1, ylim = 0:1, xaxs = "i", yaxs = "i",
                   axes = FALSE, bty = "n")
    do.call(graphics::legend, legend_args)
  }
  do.call(bgplot3d, c(list(quote(draw())), bg_args))
}

# legend()'s text arguments, checked before anything is drawn: invalid UTF-8
# would otherwise fail inside the PNG device, part way through the picture
# that bgplot3d() then shows. Positional arguments are matched as legend()
# matches them; a character `y` with no `legend` is the legend.
check_legend_text <- function(legend_args) {
  call <- match.call(graphics::legend, as.call(c(list(quote(legend)), legend_args)))
  texts <- list(legend = call$legend, title = call$title)
  if (is.null(texts$legend) && is.character(call$y)) texts$legend <- call$y
  for (name in names(texts)) {
    value <- texts[[name]]
    if (is.character(value) || is.factor(value)) check_labels(value, name)
  }
  invisible(legend_args)
}
