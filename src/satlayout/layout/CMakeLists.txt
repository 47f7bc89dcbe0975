target_sources(satlayout PRIVATE
)
