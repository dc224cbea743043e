# bench/: filled by its issue.
