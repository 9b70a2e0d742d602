// The plugin's initializer (paraview_add_plugin INITIALIZERS): registers the ISR colour presets.
#ifndef isrParaViewPresets_h
#define isrParaViewPresets_h

void isr_paraview_register_presets();

#endif
