parts: !!seq []
