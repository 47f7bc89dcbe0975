parts: []
---
,