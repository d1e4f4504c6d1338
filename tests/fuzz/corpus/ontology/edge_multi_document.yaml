%YAML 1.2
--- &a
*a
...
--- second
