objects: []
---
objects: []
