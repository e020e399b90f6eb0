<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="cabinetMount" matchingRule="plug" terminalKind="compressor-suspension.cabinet" description="The grommets&apos; seat on the cabinet: the force and moment the shell puts into the cabinet">
      <TerminalMemberVariable variableName="cabinet.Fx" memberName="Fx" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Fy" memberName="Fy" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Fz" memberName="Fz" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Mx" memberName="Mx" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.My" memberName="My" variableKind="signal"/>
      <TerminalMemberVariable variableName="cabinet.Mz" memberName="Mz" variableKind="signal"/>
    </Terminal>
    <Terminal name="shaft" matchingRule="plug" terminalKind="compressor-suspension.shaft" description="The crank shaft: the crank speed and its rate in (from the drive)">
      <TerminalMemberVariable variableName="crank.speed" memberName="speed" variableKind="signal"/>
      <TerminalMemberVariable variableName="crank.speedRate" memberName="speedRate" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
