%YAML 1.2
---
parts: []
