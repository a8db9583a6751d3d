#' Lay out widgets in a row
#'
#' `asRow()` arranges HTML objects (widgets of [rglwidget()], other
#' htmlwidgets, HTML tags or text) for display: the first objects in a
#' column, the `last` ones side by side in a row under them, with relative
#' widths `colsize`. rgl builds this with the manipulateWidget package;
#' rglvtk builds the same layout with htmltools (flexbox), so that it needs
#' no more packages. The result is itself such an object: `asRow()` of one
#' result of `asRow()` lays out its objects again. `\%>\%` is magrittr's pipe,
#' which rgl re-exports for writing `rglwidget() \%>\% asRow(...)`.
#'
#' @param ... The objects, or a single result of `asRow()` to lay out again.
#' @param last If not `NA`, how many of the objects (the last ones) go in the
#'   row; the ones before stay in a column above it. `NA`: all of them.
#' @param height An optional height of the row in pixels.
#' @param colsize Relative widths of the columns of the row, recycled.
#' @return An HTML object (class `rglvtkRow`, an htmltools tag) that prints
#'   in a viewer or document; `\%>\%` returns what `rhs` does.
#' @examples
#' open3d(windowRect = c(0, 0, 200, 200))
#' spheres3d(0, 0, 0, color = "red")
#' row <- rglwidget(width = 200, height = 200) %>%
#'   asRow("A red sphere", last = 2, colsize = c(2, 1))
#' class(row)
#' close3d()
#' @export
asRow <- function(..., last = NA, height = NULL, colsize = 1) {
  if (!requireNamespace("htmltools", quietly = TRUE)) {
    stop("asRow() needs the htmltools package", call. = FALSE)
  }
  items <- list(...)
  if (length(items) == 1L && inherits(items[[1]], "rglvtkRow")) {
    items <- attr(items[[1]], "rglvtkItems")
  }
  n <- length(items)
  if (!n) stop_arg("...", "must hold at least one object")
  if (!identical(last, NA)) last <- check_count(last, "last", min = 0, max = n)
  else last <- n
  if (!is.null(height)) height <- check_number(height, "height", min = 0)
  if (!is.numeric(colsize) || !length(colsize) || any(!is.finite(colsize)) ||
      any(colsize <= 0)) {
    stop_arg("colsize", "must be positive relative widths")
  }
  in_row <- seq_len(n) > n - last
  widths <- rep_len(colsize, max(1L, last))
  as_html <- function(x) if (is.character(x)) htmltools::tags$span(x) else x
  cells <- Map(function(item, w) {
    htmltools::tags$div(style = sprintf("flex: %s 1 0; min-width: 0;", format(w)), as_html(item))
  }, items[in_row], widths[seq_len(last)])
  row_style <- "display: flex; flex-direction: row; align-items: center;"
  if (!is.null(height)) row_style <- paste0(row_style, sprintf(" height: %spx;", format(height)))
  column <- lapply(items[!in_row], function(item) htmltools::tags$div(as_html(item)))
  out <- htmltools::tags$div(style = "display: flex; flex-direction: column;",
                             column, htmltools::tags$div(style = row_style, cells))
  out <- htmltools::browsable(out)
  attr(out, "rglvtkItems") <- items
  class(out) <- c("rglvtkRow", class(out))
  out
}

#' @rdname asRow
#' @param lhs,rhs For `\%>\%`: a value and the call it is piped into.
#' @usage lhs \%>\% rhs
#' @name %>%
#' @importFrom magrittr %>%
#' @export %>%
NULL
