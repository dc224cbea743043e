# io/: filled by its issue.
