# owned by its module; filled in by its author
