# Argument checks: each names the argument and says what was wrong, and runs
# before anything is changed, so a bad call leaves devices and scenes as they
# were.

stop_arg <- function(name, what) {
  stop(sprintf("'%s' %s", name, what), call. = FALSE)
}

check_count <- function(x, name, min = 1, max = .Machine$integer.max) {
  if (!is.numeric(x) || length(x) != 1L || is.na(x) || !is.finite(x) || x != round(x)) {
    stop_arg(name, "must be a single whole number")
  }
  if (x < min || x > max) {
    stop_arg(name, sprintf("must be between %s and %s, not %s", format(min), format(max),
                           format(x)))
  }
  as.integer(x)
}

check_flag <- function(x, name, na_ok = FALSE) {
  if (!is.logical(x) || length(x) != 1L || (!na_ok && is.na(x))) {
    stop_arg(name, if (na_ok) "must be TRUE, FALSE or NA" else "must be TRUE or FALSE")
  }
  x
}

check_string <- function(x, name) {
  if (!is.character(x) || length(x) != 1L || is.na(x) || !nzchar(x)) {
    stop_arg(name, "must be a single non-empty character string")
  }
  x
}

check_choice <- function(x, name, choices) {
  x <- check_string(x, name)
  hit <- pmatch(tolower(x), choices)
  if (is.na(hit)) {
    stop_arg(name, sprintf("must be one of %s, not \"%s\"",
                           paste0('"', choices, '"', collapse = ", "), x))
  }
  choices[hit]
}
