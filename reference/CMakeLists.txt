# reference/: filled by its issue.
