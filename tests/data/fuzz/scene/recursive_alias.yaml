objects: &o [*o]
