a: &x [1,2]
b: *x
---
width: 3
