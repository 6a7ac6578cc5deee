/* Memory of QEMU's mps2-an386 (Arm AN386, Cortex-M4): 4 MB SSRAM1 at 0 holds code and the vector
 * table; 4 MB SSRAM2/3 at 0x20000000 the data, the stack at its top. QEMU loads the ELF itself,
 * so .data is linked where it runs (no copy from flash as on a real board; see
 * docs/obc-firmware.md for the LM4F120 layout). */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(reset_handler)

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text*)
        *(.rodata*)
        . = ALIGN(4);
    } > CODE

    .ARM.exidx : { *(.ARM.exidx*) } > CODE

    .data :
    {
        *(.data*)
        . = ALIGN(4);
    } > RAM

    .bss (NOLOAD) :
    {
        __bss_start = .;
        *(.bss*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    __heap_start = .;
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
