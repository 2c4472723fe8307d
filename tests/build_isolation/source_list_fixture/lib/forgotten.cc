// not listed: the check must name it
