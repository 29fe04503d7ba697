# What meson install puts into <datadir>/mcvt, the folder the installed
# library loads its assets from (MCVT_ASSETS_DIR compiled in, lib/): the
# Colour-Names table and the licence of each model, taken from assets_dir,
# and assets.sha256, the manifest mcvt-fetch-models reads there. The models
# themselves are not ours to redistribute: mcvt-fetch-models copies them
# from a folder that has them, or downloads them from the pinned upstream
# URLs, and checks each one's sha256.
fs = import('fs')

manifest = meson.project_source_root() / 'assets.sha256'
install_data(manifest, install_dir : mcvt_datadir)

# The files to install, by their manifest lines (sha256, path, source), so
# that a new model's LICENSE is installed once it is pinned there.
foreach line : fs.read(manifest).split('\n')
  fields = line.split()
  if fields.length() < 2 or fields[0].startswith('#')
    continue
  endif
  path = fields[1]
  if path == 'colornames/w2crs.f32' or fs.name(path) == 'LICENSE'
    # Checked here, not left to meson install: an install without it
    # would be a library that cannot find its table.
    if not fs.is_file(assets_dir / path)
      error('@0@ is missing: meson install copies it from there; run ./setup.sh, which fills assets/, or configure with -Dassets_dir=DIR pointing at a filled folder'.format(assets_dir / path))
    endif
    install_data(assets_dir / path, install_dir : mcvt_datadir / fs.parent(path))
  endif
endforeach

fetch_models = configure_file(input : 'mcvt-fetch-models.sh', output : 'mcvt-fetch-models',
  configuration : {'INSTALLED_ASSETS_DIR' : installed_assets_dir})
install_data(fetch_models, install_dir : get_option('bindir'), install_mode : 'rwxr-xr-x')
