<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="compressorMount" matchingRule="plug" terminalKind="compressor-suspension.mount" description="The four springs&apos; seat on the shell: the springs&apos; load at B in, the shell&apos;s motion at B out">
      <TerminalMemberVariable variableName="load.Fx" memberName="Fx" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.Fy" memberName="Fy" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.Fz" memberName="Fz" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.Mx" memberName="Mx" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.My" memberName="My" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.Mz" memberName="Mz" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.x" memberName="x" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.y" memberName="y" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.z" memberName="z" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.theta" memberName="theta" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.psi" memberName="psi" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vx" memberName="vx" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vy" memberName="vy" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.vz" memberName="vz" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaX" memberName="omegaX" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaY" memberName="omegaY" variableKind="signal"/>
      <TerminalMemberVariable variableName="shell.omegaZ" memberName="omegaZ" variableKind="signal"/>
    </Terminal>
    <Terminal name="cabinetMount" matchingRule="plug" terminalKind="compressor-suspension.cabinet" description="The grommets&apos; seat on the cabinet: the force and moment the shell puts into the cabinet">
      <TerminalMemberVariable variableName="cabinet.Fx" memberName="Fx" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Fy" memberName="Fy" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Fz" memberName="Fz" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Mx" memberName="Mx" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.My" memberName="My" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Mz" memberName="Mz" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
