# A geometry block that holds itself through an alias (a node cannot contain itself).
name: self
geometry: &g
  type: rings
  inner: *g
