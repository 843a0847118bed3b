name: bad
---
name: worse
