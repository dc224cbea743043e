# cli/: filled by its issue.
