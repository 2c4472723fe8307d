// globbed
