# Compiler settings applied to deroa's own targets only (third-party headers come in as SYSTEM).
function(deroa_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(DEROA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DEROA_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=${DEROA_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=${DEROA_SANITIZE})
  endif()
endfunction()
